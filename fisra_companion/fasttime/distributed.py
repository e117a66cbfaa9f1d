"""Dask, for the commands that spread work (``fisra train``, ``fisra eval``).

Dask is an optional extra: it is imported only when ``--workers`` or
``--dask`` asks for it.
"""

from __future__ import annotations

import logging
from collections.abc import Iterator
from contextlib import contextmanager

from fisra_companion.errors import UsageError

# Dask's defaults for a local worker, undone: they cost the numpy work of a task here
# about a quarter of its time, measured (docs/benchmarks.md). MALLOC_TRIM_THRESHOLD_
# makes glibc hand every large temporary array back to the kernel and fault it in
# again; the statistical profiler, the 20 ms event-loop tick and the system monitor
# take the GIL from the task many times a second, for a dashboard nobody opens.
WORKER_CONFIG = {
    "distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_": None,
    "distributed.worker.profile.enabled": False,
    "distributed.admin.tick.interval": "1s",
    "distributed.admin.system-monitor.interval": "5s",
}


@contextmanager
def dask_client(workers: int | None, address: str | None) -> Iterator[object | None]:
    """A Dask client for ``--dask ADDRESS`` (a running scheduler) or ``--workers N``
    (a local cluster of N single-threaded processes), or None when neither is given."""
    if not workers and not address:
        yield None
        return
    if workers is not None and workers < 1:
        raise UsageError(f"--workers: expected >= 1, got {workers}")
    try:
        import dask
        from dask.distributed import Client, LocalCluster
    except ImportError:
        raise UsageError(
            "--workers/--dask need Dask: pip install 'fisra-companion[dask]'"
        ) from None
    cluster = None
    if address:
        try:
            client = Client(address, timeout=10)
        except OSError as exc:
            raise UsageError(f"--dask: cannot reach the scheduler at {address}: {exc}") from None
    else:
        # Quiet workers: a worker that heartbeats the scheduler as it closes logs a
        # harmless traceback. A task's own exception still reaches us through gather.
        with dask.config.set(WORKER_CONFIG):
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                   dashboard_address=None, silence_logs=logging.CRITICAL)  # fmt: skip
        client = Client(cluster)
    try:
        yield client
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def n_workers(client) -> int:
    return len(client.scheduler_info()["workers"]) or 1
