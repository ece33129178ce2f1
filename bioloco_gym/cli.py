"""The ``bioloco`` command: benchmarks, claim reports, training, evaluation, videos, env cards (thin shims)."""

from __future__ import annotations

import argparse
import json
import os
import sys

from bioloco_gym.rl.config import VEC_ENVS

#: ``bioloco claims`` reports (the keys of ``bioloco_gym.claims.reports.REPORTS``; a test keeps them equal), named
#: here so that ``--help`` does not import the simulation stack.
CLAIM_REPORTS = ("lilibot", "dacbot", "pneumatic", "mlcpg", "ubot")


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


def _bench_sweep(args: argparse.Namespace) -> None:
    from bioloco_gym.bench.sweep import bench_sweep, parse_axis

    axes = [parse_axis(spec) for spec in args.param]
    kwargs = json.loads(args.env_kwargs) if args.env_kwargs else {}
    results = bench_sweep(
        args.env,
        axes,
        args.out,
        env_kwargs=kwargs,
        seeds=args.seeds,
        seconds=args.seconds,
        workers=args.workers,
        backend=args.backend,
    )
    print(f"wrote {len(results)} runs to {args.out}/sweep.md, gait_map.png, sweep.json, sweep.csv")


def _claims(args: argparse.Namespace) -> None:
    from bioloco_gym.claims.reports import REPORTS
    from bioloco_gym.validation import require_choice

    for name in args.robot:
        require_choice("robot", name, CLAIM_REPORTS)
    for name in args.robot or list(REPORTS):
        print(f"## {name}", flush=True)
        for line in REPORTS[name]():
            print(line, flush=True)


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

    kwargs = json.loads(args.env_kwargs) if args.env_kwargs else {}
    print(render_video(args.env_id, args.out, policy=args.policy, seconds=args.seconds, seed=args.seed, **kwargs))


def _train(args: argparse.Namespace) -> None:
    import torch

    from bioloco_gym.rl.train import train

    torch.set_num_threads(args.threads)
    summary = train(
        args.algo,
        args.env,
        args.out,
        timesteps=args.timesteps,
        seed=args.seed,
        n_envs=args.n_envs,
        vec_env=args.vec_env,
        eval_freq=args.eval_freq,
        eval_episodes=args.eval_episodes,
        progress_bar=not args.no_progress,
    )
    print(f"saved {args.out}/model.zip; final evaluation: {summary}")


def _evaluate(args: argparse.Namespace) -> None:
    import gymnasium as gym

    from bioloco_gym.rl.evaluation import evaluate_policy, format_table, summarise
    from bioloco_gym.rl.policies import policy_for

    kwargs = json.loads(args.env_kwargs) if args.env_kwargs else {}
    rows = {}
    for spec in args.policy:
        policy = policy_for(gym.make(args.env, **kwargs), spec)
        metrics = evaluate_policy(args.env, policy, seeds=args.seeds, seconds=args.seconds, **kwargs)
        rows[spec] = summarise(metrics)
        if args.gait_diagram:
            from bioloco_gym.bench.rollout import rollout

            env = gym.make(args.env, max_episode_steps=10**7, **kwargs)
            run = rollout(env, policy, args.seconds, seed=args.seeds[0])
            name = spec.replace("/", "_").strip("_.") or "policy"
            print(run.gait_diagram(f"{args.gait_diagram}/{name}.png", title=f"{args.env} {spec}"))
    print(format_table(rows))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)


def _plot_curves(args: argparse.Namespace) -> None:
    from bioloco_gym.rl.curves import plot_curves

    runs = dict(item.split("=", 1) for item in args.run)
    print(plot_curves(runs, args.out, tag=args.tag, reference=args.reference))


def _info(args: argparse.Namespace) -> None:
    from bioloco_gym.cards import env_card

    print(env_card(args.env_id))


def _list(_: argparse.Namespace) -> None:
    from bioloco_gym.registration import BODY_ENVS, CONTROLLER_ENVS

    for env_id in [*CONTROLLER_ENVS, *BODY_ENVS]:
        print(env_id)


class _DefaultsHelp(argparse.HelpFormatter):
    """Help lines end with the option's default, where it has one worth showing (not None or a bare flag's False)."""

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        hidden = action.default is None or action.default is False or action.default == argparse.SUPPRESS
        if hidden or "%(default)" in text or not action.option_strings:
            return text
        return f"{text} (default: %(default)s)"


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``bioloco``."""
    parser = argparse.ArgumentParser(prog="bioloco", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)

    bench = sub.add_parser("bench", help="benchmarks").add_subparsers(dest="bench", required=True)
    gaits = bench.add_parser(
        "gaits", help="gait-emergence benchmark (report with gait diagrams)", formatter_class=_DefaultsHelp
    )
    gaits.add_argument("--out", default="bench_out/gaits", help="folder for report.md, results.json/.csv, figures")
    gaits.add_argument("--env", action="append", help="env id (repeatable; default: all controller envs)")
    gaits.add_argument("--quick", action="store_true", help="one seed, 20 s per run")
    gaits.add_argument("--seeds", type=int, nargs="*", help="seeds per condition (default 0 1 2; --quick: 0)")
    gaits.add_argument("--seconds", type=float, help="simulated seconds per run (default 30; --quick: 20)")
    gaits.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="parallel runs")
    gaits.add_argument("--backend", choices=["process", "ray"], default="process", help="how runs are spread")
    gaits.set_defaults(func=_bench_gaits)

    sweep = bench.add_parser(
        "sweep",
        help="gait map: the gait over a grid of one or two controller parameters or env keywords",
        formatter_class=_DefaultsHelp,
        description="Every other parameter stays at the paper's preset; each grid point runs for every seed and its "
        "gait is measured as in 'bioloco bench gaits'. Example: bioloco bench sweep --env "
        "BioLoco/PneumaticQuadruped-v0 --param feedback_gain=0,0.03,0.3 --param drive=1.7:2.1:3",
    )
    sweep.add_argument("--env", required=True, help="a controller env id (bioloco list)")
    sweep.add_argument(
        "--param",
        action="append",
        required=True,
        help="'name=v1,v2,...' or 'name=start:stop:count': a controller parameter (physical units) or a numeric "
        "gym.make keyword such as belt_speed (bioloco info <id>); once or twice",
    )
    sweep.add_argument("--env-kwargs", help="JSON gym.make keywords, e.g. '{\"belt_speed\": 0.75}'")
    sweep.add_argument("--seeds", type=int, nargs="*", default=[0], help="seeds per grid point")
    sweep.add_argument("--seconds", type=float, default=20.0, help="simulated seconds per run")
    sweep.add_argument("--out", default="bench_out/sweep", help="folder for sweep.md, gait_map.png, sweep.json/.csv")
    sweep.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="parallel runs")
    sweep.add_argument("--backend", choices=["process", "ray"], default="process", help="how runs are spread")
    sweep.set_defaults(func=_bench_sweep)

    speed = bench.add_parser("speed", help="env throughput against raw mj_step", formatter_class=_DefaultsHelp)
    speed.add_argument("--env", action="append", help="env id (repeatable; default: every registered id)")
    speed.add_argument("--out", default="bench_out/speed.json", help="JSON of the table")
    speed.add_argument("--steps", type=int, default=500, help="env steps per timed repeat")
    speed.add_argument("--repeats", type=int, default=5, help="timed repeats (the median is reported)")
    speed.add_argument("--vec", type=int, nargs="*", default=[1, 4, 16], help="vector env sizes to time")
    speed.add_argument("--vec-steps", type=int, default=100, help="vector steps per size")
    speed.set_defaults(func=_bench_speed)

    render = sub.add_parser("render", help="headless MP4 of an env", formatter_class=_DefaultsHelp)
    render.add_argument("env_id", help="a registered id (bioloco list)")
    render.add_argument(
        "--policy",
        default="hand-tuned",
        help="'hand-tuned' ('hand-tuned:name=value,...' replaces some preset values), a run folder, or a shipped agent",
    )
    render.add_argument("--seconds", type=float, default=10.0, help="simulated seconds")
    render.add_argument("--seed", type=int, default=0, help="reset seed")
    render.add_argument("--out", default="run.mp4", help="MP4 to write")
    render.add_argument("--env-kwargs", help='JSON, e.g. \'{"leg_config": "inward"}\'')
    render.set_defaults(func=_render)

    train = sub.add_parser(
        "train", help="train an SB3 agent with the hyperparameters of agents/", formatter_class=_DefaultsHelp
    )
    train.add_argument("--algo", choices=["ppo", "sac"], default="ppo", help="agents/<algo>.yml holds its settings")
    train.add_argument("--env", default="BioLoco/Lilibot-v0", help="env id (an entry of agents/envs.yml)")
    train.add_argument("--timesteps", type=int, help="env steps (default: the hyperparameter file's)")
    train.add_argument("--seed", type=int, default=0, help="training seed")
    train.add_argument("--n-envs", type=int, help="parallel training envs (default: the hyperparameter file's)")
    train.add_argument("--vec-env", choices=VEC_ENVS, default="dummy", help="one process, or one per env (as RL Zoo)")
    train.add_argument("--out", default="runs/ppo_lilibot", help="run folder: model, config, statistics, logs")
    train.add_argument("--eval-freq", type=int, default=10_000, help="env steps between evaluations")
    train.add_argument("--eval-episodes", type=int, default=2, help="episodes per evaluation")
    train.add_argument("--threads", type=int, default=1, help="torch threads")
    train.add_argument("--no-progress", action="store_true", help="no progress bar")
    train.set_defaults(func=_train)

    evaluate = sub.add_parser(
        "evaluate", help="speed, cost of transport, gait, convergence, falls", formatter_class=_DefaultsHelp
    )
    evaluate.add_argument("--env", default="BioLoco/Lilibot-v0", help="env id")
    evaluate.add_argument(
        "--policy",
        action="append",
        default=None,
        help="'hand-tuned' (the default; 'hand-tuned:name=value,...' replaces some preset values), a run folder, or a "
        "shipped agent name (repeatable)",
    )
    evaluate.add_argument("--seeds", type=int, nargs="*", default=[0, 1, 2, 3, 4], help="one episode per seed")
    evaluate.add_argument("--seconds", type=float, default=20.0, help="simulated seconds per episode")
    evaluate.add_argument("--env-kwargs", help="JSON, e.g. '{\"payload_kg\": 1.25}'")
    evaluate.add_argument("--gait-diagram", help="folder for one gait diagram per policy")
    evaluate.add_argument("--json", help="write the table as JSON")
    evaluate.set_defaults(func=_evaluate)

    curves = sub.add_parser("plot-curves", help="learning curves from TensorBoard logs", formatter_class=_DefaultsHelp)
    curves.add_argument("--run", action="append", required=True, help="NAME=RUN_DIR (repeatable)")
    curves.add_argument("--tag", default="gait/speed", help="TensorBoard scalar to plot")
    curves.add_argument("--reference", type=float, help="a horizontal line, e.g. the hand-tuned value")
    curves.add_argument("--out", default="curves.png", help="figure to write")
    curves.set_defaults(func=_plot_curves)

    claims = sub.add_parser(
        "claims",
        help="measure every number of the README's claim sections (20 s to 2 minutes per robot)",
        formatter_class=_DefaultsHelp,
    )
    claims.add_argument(
        "robot",
        nargs="*",  # checked in _claims: argparse refuses an empty list against choices
        help=f"which systems' claims, of {', '.join(CLAIM_REPORTS)} (default: all)",
    )
    claims.set_defaults(func=_claims)

    info = sub.add_parser("info", help="an env's card: spaces, clocks, parameters and preset, keywords, info keys")
    info.add_argument("env_id", help="a registered id (bioloco list)")
    info.set_defaults(func=_info)

    sub.add_parser("list", help="registered env ids").set_defaults(func=_list)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``bioloco`` console script."""
    args = build_parser().parse_args(argv)
    if getattr(args, "command", None) == "evaluate" and not args.policy:
        args.policy = ["hand-tuned"]
    try:
        args.func(args)
    except ValueError as err:
        print(f"bioloco: error: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
