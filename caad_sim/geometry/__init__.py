"""Oriented boxes, polylines and frame transforms, vectorised over numpy arrays."""

from caad_sim.geometry.boxes import box_clearance, box_corners, box_polygons, boxes_overlap
from caad_sim.geometry.frames import from_ego_frame, to_ego_frame, wrap_angle
from caad_sim.geometry.polyline import Polyline, offset_polyline, resample_polyline

__all__ = [
    "box_clearance", "box_corners", "box_polygons", "boxes_overlap",
    "to_ego_frame", "from_ego_frame", "wrap_angle",
    "Polyline", "resample_polyline", "offset_polyline",
]
