"""The ``bioloco`` command: benchmarks, rendering and env listing (thin shims over importable functions)."""

from __future__ import annotations

import argparse
import json
import os
import sys


def _bench_gaits(args: argparse.Namespace) -> None:
    from bioloco_gym.bench.gaits import bench_gaits

    seconds = args.seconds or (20.0 if args.quick else 30.0)
    seeds = args.seeds or ([0] if args.quick else [0, 1, 2])
    results = bench_gaits(
        args.out,
        env_ids=args.env or None,
        seeds=seeds,
        seconds=seconds,
        workers=args.workers,
        backend=args.backend,
    )
    print(f"wrote {len(results)} runs to {args.out}/report.md, results.json, results.csv")


def _bench_speed(args: argparse.Namespace) -> None:
    from bioloco_gym.bench.speed import bench_speed

    bench_speed(
        args.env or None,
        out=args.out,
        steps=args.steps,
        repeats=args.repeats,
        vec_sizes=tuple(args.vec),
        vec_steps=args.vec_steps,
    )


def _render(args: argparse.Namespace) -> None:
    from bioloco_gym.bench.render import render_video

    if args.policy != "hand-tuned":
        raise SystemExit("only --policy hand-tuned is available yet")
    kwargs = json.loads(args.env_kwargs) if args.env_kwargs else {}
    print(render_video(args.env_id, args.out, seconds=args.seconds, seed=args.seed, **kwargs))


def _list(_: argparse.Namespace) -> None:
    from bioloco_gym.registration import BODY_ENVS, CONTROLLER_ENVS

    for env_id in [*CONTROLLER_ENVS, *BODY_ENVS]:
        print(env_id)


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``bioloco``."""
    parser = argparse.ArgumentParser(prog="bioloco", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)

    bench = sub.add_parser("bench", help="benchmarks").add_subparsers(dest="bench", required=True)
    gaits = bench.add_parser("gaits", help="gait-emergence benchmark (report with gait diagrams)")
    gaits.add_argument("--out", default="bench_out/gaits")
    gaits.add_argument("--env", action="append", help="env id (repeatable; default: all controller envs)")
    gaits.add_argument("--quick", action="store_true", help="one seed, 20 s per run")
    gaits.add_argument("--seeds", type=int, nargs="*")
    gaits.add_argument("--seconds", type=float)
    gaits.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    gaits.add_argument("--backend", choices=["process", "ray"], default="process")
    gaits.set_defaults(func=_bench_gaits)

    speed = bench.add_parser("speed", help="env throughput against raw mj_step")
    speed.add_argument("--env", action="append")
    speed.add_argument("--out", default="bench_out/speed.json")
    speed.add_argument("--steps", type=int, default=500)
    speed.add_argument("--repeats", type=int, default=5)
    speed.add_argument("--vec", type=int, nargs="*", default=[1, 4, 16])
    speed.add_argument("--vec-steps", type=int, default=100)
    speed.set_defaults(func=_bench_speed)

    render = sub.add_parser("render", help="headless MP4 of an env")
    render.add_argument("env_id")
    render.add_argument("--policy", default="hand-tuned")
    render.add_argument("--seconds", type=float, default=10.0)
    render.add_argument("--seed", type=int, default=0)
    render.add_argument("--out", default="run.mp4")
    render.add_argument("--env-kwargs", help='JSON, e.g. \'{"leg_config": "inward"}\'')
    render.set_defaults(func=_render)

    sub.add_parser("list", help="registered env ids").set_defaults(func=_list)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``bioloco`` console script."""
    args = build_parser().parse_args(argv)
    try:
        args.func(args)
    except ValueError as err:
        print(f"bioloco: error: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
