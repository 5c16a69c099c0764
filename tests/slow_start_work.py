"""A pool's work function whose module takes 3 s to import: a worker's start-up that is slower than
a route's wall-clock limit (tests/test_process_faults.py)."""

import time

time.sleep(3.0)


def echo(task, *args):
    return {"task": task.id}
