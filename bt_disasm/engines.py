"""Where benchmark episodes run: a local process pool, or Ray (a local Ray, or an existing cluster).

Why every episode gets a process of its own on both engines: PyBullet and OMPL keep global state, so two
episodes in one process could influence each other; the pool uses ``max_tasks_per_child=1`` and Ray
``max_calls=1``. Episodes are deterministic per seed, so both engines give identical per-episode results
(everything but the wall-clock fields).

Ray is an optional extra (``pip install 'bt_disasm[ray]'``); the core never imports it.
"""

from __future__ import annotations

from concurrent.futures import ProcessPoolExecutor, as_completed
from multiprocessing import get_context
from typing import Any, Callable, Sequence

ENGINES = ("local", "ray")


class EngineError(RuntimeError):
    """An engine that cannot be used (Ray not installed, no cluster at the address)."""


def run_tasks(
    fn: Callable[..., dict],
    tasks: Sequence[tuple],
    *,
    engine: str = "local",
    jobs: int = 2,
    address: str | None = None,
    on_result: Callable[[dict], None] | None = None,
) -> list[dict]:
    """``fn(*task)`` for every task, each in a fresh process; results in completion order, ``on_result`` told
    of each as it finishes. ``jobs``: parallel episodes on the local pool, or CPUs of a local Ray (a cluster's
    own size counts there)."""
    if engine == "local":
        return _run_local(fn, tasks, jobs, on_result)
    if engine == "ray":
        return _run_ray(fn, tasks, jobs, address, on_result)
    raise EngineError(f"unknown engine '{engine}' (available: {', '.join(ENGINES)})")


def _run_local(fn, tasks, jobs, on_result) -> list[dict]:
    out: list[dict] = []
    with ProcessPoolExecutor(jobs, mp_context=get_context("spawn"), max_tasks_per_child=1) as pool:
        futs = [pool.submit(fn, *t) for t in tasks]
        for fut in as_completed(futs):
            r = fut.result()
            out.append(r)
            if on_result is not None:
                on_result(r)
    return out


def ray_available() -> bool:
    try:
        import ray  # noqa: F401
    except ImportError:
        return False
    return True


def _run_ray(fn, tasks, jobs, address, on_result) -> list[dict]:
    try:
        import ray
    except ImportError as e:
        raise EngineError("the ray engine needs Ray: pip install 'bt_disasm[ray]' (ray==2.60.0)") from e
    started_here = not ray.is_initialized()
    if started_here:
        kwargs: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False, "configure_logging": False}
        try:
            if address:
                ray.init(address=address, **kwargs)
            else:  # a new local Ray of `jobs` CPUs, gone when this command ends (never a cluster found by chance)
                ray.init(address="local", num_cpus=jobs, **kwargs)
        except Exception as e:  # noqa: BLE001 - Ray raises ConnectionError, RuntimeError, ...
            raise EngineError(f"cannot start or reach Ray{' at ' + address if address else ''}: {e}") from e
    try:
        remote = ray.remote(num_cpus=1, max_calls=1, max_retries=0)(fn)
        pending = [remote.remote(*t) for t in tasks]
        out: list[dict] = []
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            for ref in done:
                r = ray.get(ref)
                out.append(r)
                if on_result is not None:
                    on_result(r)
        return out
    finally:
        if started_here:
            ray.shutdown()
