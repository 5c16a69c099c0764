"""Reading Rerun recordings back in tests."""

import rerun as rr


def rows(path, entity):
    """(step, record batch) of every temporal chunk of `entity`, read with the footer (store())."""
    out = []
    for chunk in rr.chunk.RrdReader(path).store().stream():
        if chunk.entity_path == entity and not chunk.is_static:
            out.append(chunk.to_record_batch())
    return out


def column(batches, name):
    """One value per row: a cell is a list of one instance (Scalars, TextLog) or a scalar (index)."""
    return [v[0] if isinstance(v, list) and len(v) == 1 else v for b in batches for v in b.column(name).to_pylist()]
