import numpy as np
import shapely

from caad_sim.geometry import (
    Polyline,
    box_clearance,
    box_corners,
    box_polygons,
    boxes_overlap,
    from_ego_frame,
    resample_polyline,
    to_ego_frame,
)


def test_box_corners_follow_heading():
    c = box_corners(10.0, 5.0, np.pi / 2, 4.0, 2.0)
    # heading north: the front-left corner is north-west of the centre
    assert np.allclose(c[0], [9.0, 7.0])
    assert np.allclose(c[2], [11.0, 3.0])


def test_boxes_touching_and_apart():
    a = box_polygons(0.0, 0.0, 0.0, 4.0, 2.0)
    assert shapely.intersects(a, box_polygons(3.9, 0.0, 0.0, 4.0, 2.0))
    assert not shapely.intersects(a, box_polygons(4.05, 0.0, 0.0, 4.0, 2.0))
    # rotated by 45 degrees, its corner reaches 2.12 m back towards the first box
    assert shapely.intersects(a, box_polygons(4.05, 0.0, np.pi / 4, 4.0, 2.0))


def test_polyline_projection_is_signed():
    p = Polyline(np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]]))
    s, lat = p.project(np.array([[5.0, 1.0], [11.0, 5.0]]))
    assert np.allclose(s, [5.0, 15.0])
    assert np.allclose(lat, [1.0, -1.0])  # left of the first leg, right of the second


def test_resample_and_frames_round_trip():
    pts = resample_polyline(np.array([[0.0, 0.0], [10.5, 0.0]]), 1.0)
    assert len(pts) == 12 and np.isclose(pts[-1, 0], 10.5)
    xy = np.array([[3.0, 4.0], [-1.0, 2.0]])
    back = from_ego_frame(to_ego_frame(xy, 1.0, 2.0, 0.7), 1.0, 2.0, 0.7)
    assert np.allclose(back, xy)
    assert np.allclose(to_ego_frame([[1.0, 3.0]], 1.0, 2.0, np.pi / 2), [[1.0, 0.0]])


def test_projection_extends_past_either_end_only_when_asked():
    line = Polyline(np.array([[0.0, 0.0], [10.0, 0.0], [20.0, 5.0]]))
    pts = np.array([[25.0, 9.0], [-3.0, 1.0], [5.0, -2.0]])
    s, lat = line.project(pts, extend=True)
    # past the end, along the last segment (10, 5) from (10, 0): (15*10 + 9*5) / sqrt(125) on, (10*9 - 5*15) / sqrt(125) left
    np.testing.assert_allclose(s, [10.0 + 195.0 / np.sqrt(125.0), -3.0, 5.0])
    np.testing.assert_allclose(lat, [15.0 / np.sqrt(125.0), 1.0, -2.0])
    s_clamped, _ = line.project(pts)
    np.testing.assert_allclose(s_clamped, [line.length, 0.0, 5.0])


def test_boxes_overlap_agrees_with_shapely_on_random_boxes():
    rng = np.random.default_rng(7)
    n = 4000
    a = [rng.uniform(-3, 3, n), rng.uniform(-3, 3, n), rng.uniform(-np.pi, np.pi, n), rng.uniform(0.3, 6, n), rng.uniform(0.3, 2.5, n)]
    b = [rng.uniform(-3, 3, n), rng.uniform(-3, 3, n), rng.uniform(-np.pi, np.pi, n), rng.uniform(0.3, 6, n), rng.uniform(0.3, 2.5, n)]
    expected = shapely.intersects(box_polygons(*a), box_polygons(*b))
    got = boxes_overlap(*a, *b)
    assert 0.2 < expected.mean() < 0.8  # both outcomes well represented
    assert np.array_equal(got, expected)


def test_box_clearance_is_a_distance_the_boxes_keep_at_least():
    """Positive: the boxes are at least that far apart (and exactly that far when they face each
    other square on); zero or less: they overlap, as shapely says."""
    assert np.isclose(box_clearance(0.0, 0.0, 0.0, 4.0, 2.0, 7.0, 0.0, 0.0, 4.0, 2.0), 3.0)  # nose to tail, 3 m
    assert np.isclose(box_clearance(0.0, 0.0, 0.0, 4.0, 2.0, 0.0, 2.5, 0.0, 4.0, 2.0), 0.5)  # side by side
    rng = np.random.default_rng(11)
    n = 4000
    a = [rng.uniform(-5, 5, n), rng.uniform(-5, 5, n), rng.uniform(-np.pi, np.pi, n), rng.uniform(0.3, 6, n), rng.uniform(0.3, 2.5, n)]
    b = [rng.uniform(-5, 5, n), rng.uniform(-5, 5, n), rng.uniform(-np.pi, np.pi, n), rng.uniform(0.3, 6, n), rng.uniform(0.3, 2.5, n)]
    got = box_clearance(*a, *b)
    apart = shapely.distance(box_polygons(*a), box_polygons(*b))
    assert np.array_equal(got <= 0.0, shapely.intersects(box_polygons(*a), box_polygons(*b)))
    assert np.all(got[got > 0] <= apart[got > 0] + 1e-9)
    assert (got > 0).mean() > 0.3 and np.median(got[got > 0] / apart[got > 0]) > 0.7  # a distance, not just a sign


def test_sight_blocked_agrees_with_shapely_on_random_sight_lines():
    from caad_sim.geometry.sight import MIN_INSIDE, sight_blocked

    rng = np.random.default_rng(3)
    boxes = [rng.uniform(-15, 15, 8), rng.uniform(-15, 15, 8), rng.uniform(-np.pi, np.pi, 8),
             rng.uniform(0.4, 8.0, 8), rng.uniform(0.4, 2.5, 8)]
    points = rng.uniform(-20, 20, (400, 2))
    got = sight_blocked((0.5, -1.0), points, *boxes)
    rays = shapely.linestrings(np.stack([np.broadcast_to([0.5, -1.0], points.shape), points], axis=1))
    inside = shapely.length(shapely.intersection(rays[:, None], box_polygons(*boxes)[None, :]))
    clear_cut = np.abs(inside - MIN_INSIDE) > 1e-6  # rounding decides only at the threshold itself
    assert np.array_equal(got[clear_cut], (inside > MIN_INSIDE)[clear_cut])
    assert 50 < got.sum() < got.size - 50  # both answers occur
    # a sight line along a box's edge grazes it; one through its middle does not
    edge = sight_blocked((-10.0, 1.0), [[10.0, 1.0], [10.0, 0.0]], [0.0], [0.0], [0.0], [2.0], [2.0])
    assert edge[:, 0].tolist() == [False, True]


def test_pruned_nearest_segment_search_gives_the_direct_search_bit_for_bit(monkeypatch):
    """Many points on a long polyline skip the blocks of segments that cannot hold the nearest one
    (geometry/polyline.py); the projection must be the very numbers of measuring every pair, ties
    (grid coordinates) and zero-length segments (repeated points) included."""
    from caad_sim.geometry import polyline

    rng = np.random.default_rng(11)
    for trial in range(120):
        m = int(rng.integers(2, 260))
        if trial % 3 == 0:  # a smooth route at 1 m spacing
            heading = np.cumsum(rng.normal(0.0, 0.05, m))
            pts = np.cumsum(np.stack([np.cos(heading), np.sin(heading)], -1), axis=0)
        elif trial % 3 == 1:  # integer steps: many equally near segments
            pts = np.cumsum(rng.integers(-1, 2, size=(m, 2)), axis=0).astype(float)
        else:  # every point twice: zero-length segments
            pts = np.repeat(np.cumsum(rng.normal(size=(m // 2 + 1, 2)), axis=0), 2, axis=0)[:m]
        n = int(rng.integers(100, 2000))
        xy = pts[rng.integers(0, len(pts), n)] + rng.normal(0.0, rng.choice([0.01, 1.0, 10.0, 100.0]), size=(n, 2))
        if trial % 3 == 1:
            xy = np.round(xy)
        line = Polyline(pts)
        for extend in (False, True):
            monkeypatch.setattr(polyline, "DIRECT_PAIRS", 0)
            pruned = line.project(xy, extend=extend)
            monkeypatch.setattr(polyline, "DIRECT_PAIRS", 10**12)
            direct = line.project(xy, extend=extend)
            for a, b in zip(pruned, direct):
                assert np.array_equal(a, b), (trial, extend)
