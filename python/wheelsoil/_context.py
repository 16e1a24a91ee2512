"""Where a Simulation runs: the thread count of one that names none."""


def default_threads():
    """1 inside a Dask task (a worker runs its tasks on threads of its own, and several of them at
    once); else 0, the command line's default (all cores on a mesh of 4096 elements or more)."""
    try:
        from distributed import get_worker
    except ImportError:
        return 0
    try:
        get_worker()
    except ValueError:
        return 0
    return 1
