"""``uavsim train`` and ``uavsim evaluate``."""

from __future__ import annotations

import shlex
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from uavsim.cli.common import (
    ConfigOpt,
    PresetOpt,
    SetOpt,
    SplitOpt,
    check_split,
    complete_eval_target,
    complete_learning_scheme,
    resolve_config,
    user_errors,
)
from uavsim.cli.progress import slot_progress, training_progress

if TYPE_CHECKING:  # the CLI imports the simulation stack only when a command runs
    from uavsim.config.models import Config
    from uavsim.schemes.base import Controller, Scheme

    EvalTarget = tuple[Scheme, Config, Controller, Path]


def train_command(
    scheme: Annotated[
        str,
        typer.Option(
            "--scheme",
            metavar="NAME",
            help="A learning scheme: {learning_schemes}.",
            autocompletion=complete_learning_scheme,
        ),
    ],
    config: ConfigOpt = None,
    sets: SetOpt = None,
    preset: PresetOpt = None,
    steps: Annotated[
        int | None,
        typer.Option(
            metavar="N",
            help="Total env steps, all envs together (overrides the preset).",
            show_default="the preset's training.total_steps; 200000 without a preset",
        ),
    ] = None,
    seed: Annotated[
        int | None,
        typer.Option(metavar="N", help="Training seed (sets the config's seed).", show_default="0"),
    ] = None,
    out: Annotated[
        Path | None,
        typer.Option(metavar="DIR", help="Run folder.", show_default="runs/SCHEME-sSEED"),
    ] = None,
    resume: Annotated[
        bool, typer.Option("--resume", help="Continue from the last checkpoint.")
    ] = False,
    tensorboard: Annotated[bool, typer.Option("--tensorboard", help="Also log to OUT/tb.")] = False,
    no_evaluate: Annotated[
        bool, typer.Option("--no-evaluate", help="Skip evaluating the final policy.")
    ] = False,
) -> None:
    """Train a learning scheme; writes a reproducible run folder.

    Example: uavsim train --scheme proposed --preset quick --seed 1 --out runs/proposed-s1
    """
    with user_errors():
        from uavsim.errors import UserError
        from uavsim.result_files import RunFolder
        from uavsim.runner.checkpoints import TrainingInterrupted
        from uavsim.runner.controllers import scheme_controller
        from uavsim.runner.evaluation import evaluate_controller
        from uavsim.runner.training import train
        from uavsim.schemes import get_scheme

        if steps is not None and steps < 1:
            raise UserError(f"--steps must be at least 1 (got {steps})")
        sch = get_scheme(scheme)
        extra = [*(sets or [])]
        if steps is not None:
            extra.append(f"training.total_steps={steps}")
        if seed is not None:
            extra.append(f"seed={seed}")
        cfg = sch.load_config(config or [], extra or [], preset)
        run_dir = out or Path("runs") / f"{sch.name}-s{cfg.seed}"
        folder = RunFolder(run_dir)
        again = [
            "uavsim", "train", "--scheme", scheme, *_config_args(preset, config, sets),
            *(["--steps", str(steps)] if steps is not None else []),
            *(["--seed", str(seed)] if seed is not None else []),
            *(["--out", str(out)] if out is not None else []),
            *(["--tensorboard"] if tensorboard else []),
            *(["--no-evaluate"] if no_evaluate else []),
            "--resume",
        ]  # fmt: skip
        if resume and not folder.has_files():
            typer.echo(f"nothing to resume in {run_dir} (no checkpoint); training from step 0")
        try:
            with training_progress(cfg.training.total_steps, f"train {sch.name}") as progress:
                before = folder.trained_steps() if resume else None
                train(
                    sch, cfg, run_dir, resume=resume, tensorboard=tensorboard,
                    progress=progress, extra_manifest={"preset": preset},
                )  # fmt: skip
            if before is not None and before >= cfg.training.total_steps:
                typer.echo(f"{run_dir} is already trained ({before} steps); nothing to do")
            else:
                typer.echo(f"trained {sch.name} → {run_dir}")
            if not no_evaluate:
                controller = scheme_controller(sch, cfg, run_dir)
                n = cfg.training.eval_episodes
                with slot_progress(cfg.scene.n_slots, f"evaluate {sch.name} ({n} episodes)") as p:
                    res = evaluate_controller(cfg, controller, n, progress=p)
                _write_evaluation(res, cfg, folder.eval_dir(), sch.name)
        except KeyboardInterrupt as exc:
            stopped = isinstance(exc, TrainingInterrupted)
            saved = (
                f" at step {exc.steps}; checkpoint saved in {folder.checkpoints}"
                if stopped
                else "; finished results are kept"
            )
            typer.secho(f"interrupted{saved}; continue with: {shlex.join(again)}", err=True)
            raise typer.Exit(128 + exc.signum if stopped else 130) from None


def evaluate_command(
    target: Annotated[
        str,
        typer.Argument(
            metavar="RUN_OR_SCHEME",
            help="A run folder; a scheme that needs no training ({untrained_schemes}); or a "
            "learning scheme, whose run folder runs/SCHEME-sSEED is evaluated.",
            autocompletion=complete_eval_target,
        ),
    ],
    episodes: Annotated[
        int | None,
        typer.Option(
            metavar="M",
            help="Evaluation episodes.",
            show_default="the config's training.eval_episodes: 20; 2 with --preset smoke",
        ),
    ] = None,
    config: ConfigOpt = None,
    sets: SetOpt = None,
    preset: PresetOpt = None,
    out: Annotated[
        Path | None,
        typer.Option(
            metavar="DIR",
            help="Output folder.",
            show_default="the run folder itself, or runs/SCHEME-sSEED for a scheme",
        ),
    ] = None,
    split: SplitOpt = None,
) -> None:
    """Evaluate a scheme or a trained run over episodes disjoint from training.

    A run folder is evaluated with its own config into RUN/eval (the test episodes) or,
    with --split validation, into RUN/eval-validation; with --set/--config it is
    evaluated under the changed config into --out (the trained policy must still fit:
    same N, K and action layout).

    Examples: uavsim evaluate runs/proposed-s0 --episodes 20;
    uavsim evaluate heuristic --preset quick --out runs/heuristic;
    uavsim evaluate runs/proposed-s0 --set channel.p_max_dbm=35 --out runs/proposed-s0-p35
    """
    with user_errors():
        from uavsim.errors import UserError
        from uavsim.result_files import RunFolder
        from uavsim.runner.evaluation import evaluate_controller
        from uavsim.schemes import get_scheme, scheme_names

        if episodes is not None and episodes < 1:
            raise UserError(f"--episodes must be at least 1 (got {episodes})")
        check_split(split)
        split = split or "test"
        path = Path(target)
        if not path.is_dir() and target in scheme_names() and get_scheme(target).learns:
            cfg = resolve_config(config, sets, preset)
            path = _trained_run(target, cfg, _config_args(preset, config, sets))
            typer.echo(f"evaluating the run folder {path}")
        if path.is_dir():
            sch, cfg, controller, run_dir = _run_folder_target(path, config, sets, preset, out)
        elif target in scheme_names():
            sch, cfg, controller, run_dir = _untrained_target(target, config, sets, preset, out)
        elif "/" in target or path.suffix or path.exists():
            raise UserError(f"no run folder at {target}; train one with `uavsim train --out`")
        else:
            get_scheme(target)  # raises: unknown scheme, listing the known ones
        ev = RunFolder(run_dir).eval(split)
        out_dir = ev.path
        n = episodes or cfg.training.eval_episodes
        what = f"{n} {split} episodes" if split != "test" else f"{n} episodes"
        with slot_progress(cfg.scene.n_slots, f"evaluate {sch.name} ({what})") as p:
            res = evaluate_controller(cfg, controller, n, progress=p, split=split)
        label = sch.name + (f" ({split} episodes)" if split != "test" else "")
        _write_evaluation(res, cfg, out_dir, sch.name, label)
        typer.echo(f"wrote {ev.metrics}, {ev.TRAJECTORY} and {ev.UDS}")


def _run_folder_target(
    path: Path, config: list[Path] | None, sets: list[str] | None, preset: str | None,
    out: Path | None,
) -> EvalTarget:  # fmt: skip
    """(scheme, config, controller, run folder) to evaluate a trained run folder: under its
    own config into itself, or under a changed config into --out (which must be given)."""
    from uavsim.config.loader import first_difference
    from uavsim.errors import UserError
    from uavsim.result_files import RunFolder, manifest_preset
    from uavsim.runner.controllers import check_policy_fits, run_folder_config, scheme_controller
    from uavsim.runner.run_folder import read_manifest, read_run_config, write_manifest

    sch, cfg = run_folder_config(path, config, sets, preset)
    if (config or sets or preset) and out is None:
        own = read_run_config(path)
        if cfg != own:
            raise UserError(
                "evaluating a run folder under a changed config "
                f"({first_difference(own, cfg)}) needs --out DIR, "
                f"so {RunFolder(path).eval_dir()} (its own evaluation) is kept"
            )
    controller = scheme_controller(sch, cfg, path)
    check_policy_fits(controller, cfg)
    if out is not None:
        RunFolder(out).check_config(cfg, "evaluate")
        made_with = preset or manifest_preset(read_manifest(path))
        write_manifest(
            out, cfg, sch.name, {"algo": sch.algo, "policy": str(path), "preset": made_with}
        )
    return sch, cfg, controller, out or path


def _untrained_target(
    name: str, config: list[Path] | None, sets: list[str] | None, preset: str | None,
    out: Path | None,
) -> EvalTarget:  # fmt: skip
    """(scheme, config, controller, run folder) to evaluate a scheme without training."""
    from uavsim.result_files import RunFolder
    from uavsim.runner.run_folder import write_manifest
    from uavsim.schemes import get_scheme

    sch = get_scheme(name)
    cfg = sch.load_config(config or [], sets or [], preset)
    run_dir = out or Path("runs") / f"{sch.name}-s{cfg.seed}"
    RunFolder(run_dir).check_config(cfg, "evaluate")
    write_manifest(run_dir, cfg, sch.name, {"algo": None, "preset": preset})
    return sch, cfg, sch.controller(cfg), run_dir


def _config_args(
    preset: str | None, config: list[Path] | None, sets: list[str] | None
) -> list[str]:
    """The --preset/--config/--set arguments of a command, to repeat in a suggested one."""
    return [*(["--preset", preset] if preset else []),
            *(a for c in config or [] for a in ("--config", str(c))),
            *(a for s in sets or [] for a in ("--set", s))]  # fmt: skip


def _trained_run(scheme: str, cfg, options: list[str]) -> Path:
    """The run folder ``uavsim train --scheme SCHEME`` writes by default (seed from the
    config ``cfg``; ``options`` the command's :func:`_config_args`), or an error saying
    where it looked and what training it costs."""
    from uavsim.cli.plot import cpu_time
    from uavsim.config.loader import config_to_dict
    from uavsim.errors import UserError
    from uavsim.runner.cost import command_seconds
    from uavsim.schemes import get_scheme

    seed = cfg.seed

    path = Path("runs") / f"{scheme}-s{seed}"
    if path.is_dir():
        return path
    others = sorted(
        str(p) for p in Path("runs").glob(f"{scheme}-s*") if p.name[len(scheme) + 2 :].isdigit()
    )
    found = f" (there is {', '.join(others)}: evaluate it by path)" if others else ""
    cost = cpu_time(command_seconds(scheme, config_to_dict(get_scheme(scheme).configure(cfg))))
    cmd = shlex.join(["uavsim", "train", "--scheme", scheme, "--seed", str(seed), *options])
    smoke = "" if options[:2] == ["--preset", "smoke"] else "; `--preset smoke` for a first look"
    raise UserError(
        f"{scheme!r} must be trained first: no run folder {path}{found}; train it with "
        f"`{cmd}` (about {cost}{smoke}), or evaluate a run folder by path"
    )


def _write_evaluation(res, cfg, out_dir: Path, name: str, label: str | None = None) -> None:
    """Write an evaluation into ``out_dir``, print its summary (headed ``label``, default
    the scheme's name), and say which earlier evaluation of the folder, if any, it
    replaced."""
    from uavsim.result_files import EvalFolder
    from uavsim.runner.evaluation import write_evaluation

    ev = EvalFolder(out_dir)
    had = ev.holds_evaluation()
    old = ev.read_summary() if had else None
    write_evaluation(res, cfg, out_dir, name)
    _print_summary(label or name, res.summary())
    if had:
        typer.echo(f"replaced the earlier evaluation {_described(old)} in {out_dir}")


def _described(summary: dict | None) -> str:
    """``of 5 episodes (mean satisfaction 0.821)``, from an evaluation's summary.json."""
    try:
        n, sat = summary["episodes"], summary["mean_satisfaction"]
        return f"of {n} episodes (mean satisfaction {sat:.3f})"
    except (TypeError, KeyError, ValueError):
        return "(its summary.json is unreadable)"


def _print_summary(name: str, s: dict[str, float]) -> None:
    typer.echo(
        f"{name}: mean satisfaction {s['mean_satisfaction']:.3f} (episode SD "
        f"{s['mean_satisfaction_std']:.3f})"
        f" | served {s['served_fraction']:.2f} | violations b/o/c "
        f"{s['viol_boundary']:.1f}/{s['viol_obstacle']:.1f}/{s['viol_collision']:.1f}"
        f" | UAV failures {s['uav_failures']:.2f}"
    )
