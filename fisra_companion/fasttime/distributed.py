"""Dask, for the commands that spread work (``fisra train``, ``fisra eval``).

Dask is an optional extra: it is imported only when ``--workers`` or
``--dask`` asks for it.
"""

from __future__ import annotations

import logging
from collections.abc import Iterator
from contextlib import contextmanager

from fisra_companion.errors import UsageError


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
