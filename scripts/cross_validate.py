#!/usr/bin/env python3
"""Leave-sequences-out cross-validation over a training split: the estimate every recipe,
threshold or model choice is made on, so the reported split (e.g. kitti_val) is never used to
choose. The training split's scenes (sorted) are dealt into --folds folds (scene k goes to fold
k mod folds); for each fold and seed a model is trained on the other folds with train.py and the
held-out fold is tracked and scored with the official devkit. A baseline tracker instead of a
recipe (--tracker simpletrack, ogr3mot-heuristic, ...) is scored on the same folds, which gives
its own cross-validation estimate for the honesty check (CV estimate vs val).

Everything is cached under --out/<name>/: a call that finds a model or a score skips that step.
The fold splits are written into the dataroot's splits.json (cv<folds>_<k>_train / _heldout),
which both train.py and the devkit read.

Examples (KITTI, after scripts/convert_kitti.py; the third scores recipe new_L2's models with
another tracking config):
  D="--sequences /tmp/kitti/sequences --dataroot /tmp/kitti/nuscenes --version v1.0-kitti \\
     --train-split kitti_train --config config/tracker_kitti.yaml --out /tmp/cv"
  scripts/cross_validate.py $D --name new_L2 --seeds 0,1 -- --iterations 2
  scripts/cross_validate.py $D --name simpletrack --tracker simpletrack
  scripts/cross_validate.py $D --name new_L2_classifier_score --models-of new_L2 --seeds 0,1 \
      --track-config my_track_score.yaml
Everything after -- goes to train.py. Needs the bindings (ogr3mot_py) on PYTHONPATH."""
import argparse
import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Dict, List

import numpy as np

SCRIPTS = Path(__file__).resolve().parent


def run(command: List[str]) -> None:
    print("+", " ".join(command), flush=True)
    subprocess.run(command, check=True)


def write_fold_splits(splits_file: Path, train_split: str, folds: int) -> List[str]:
    """Adds the fold splits to splits.json; returns the held-out split names in fold order."""
    splits = json.loads(splits_file.read_text())
    scenes = sorted(splits[train_split])
    if len(scenes) < folds:
        raise SystemExit(f"{train_split} has {len(scenes)} scenes, fewer than {folds} folds")
    names = []
    for k in range(folds):
        held_out = [s for i, s in enumerate(scenes) if i % folds == k]
        splits[f"cv{folds}_{k}_heldout"] = held_out
        splits[f"cv{folds}_{k}_train"] = [s for s in scenes if s not in held_out]
        names.append(f"cv{folds}_{k}_heldout")
    text = json.dumps(splits, indent=1)
    if splits_file.read_text() != text:  # atomically: other runs and the devkit may be reading it
        partial = splits_file.with_name(f".{splits_file.name}.{os.getpid()}")
        partial.write_text(text)
        os.replace(partial, splits_file)
    return names


def score(args: argparse.Namespace, split: str, tracker: str, out: Path, model: Path = None) -> dict:
    """The devkit's metrics of one held-out fold: {"overall": ..., "per_class": ...}."""
    metrics = out / "benchmark.json"
    if not metrics.exists():
        command = [sys.executable, str(SCRIPTS / "benchmark_tracking.py"), "--sequences", str(args.sequences),
                   "--dataroot", str(args.dataroot), "--version", args.version, "--split", split,
                   "--config", str(args.track_config or args.config), "--trackers", tracker, "--jobs", "1",
                   "--out", str(out)]
        if model is not None:
            command += ["--model", str(model)]
        run(command)
    return json.loads(metrics.read_text())[tracker]


def main() -> int:
    argv = sys.argv[1:]
    train_arguments = argv[argv.index("--") + 1:] if "--" in argv else []
    argv = argv[:argv.index("--")] if "--" in argv else argv
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sequences", type=Path, required=True, help="folder of sequence files")
    parser.add_argument("--dataroot", type=Path, required=True, help="nuScenes-schema ground truth root")
    parser.add_argument("--version", required=True, help="table folder, e.g. v1.0-kitti")
    parser.add_argument("--train-split", required=True, help="the split whose scenes are folded")
    parser.add_argument("--config", type=Path, required=True, help="pipeline YAML (training and tracking)")
    parser.add_argument("--folds", type=int, default=3, help="number of folds")
    parser.add_argument("--seeds", default="0", help="comma-separated training seeds")
    parser.add_argument("--tracker", default="ogr3mot-nmp",
                        help="ogr3mot-nmp trains a model per fold and seed; any other row of "
                             "benchmark_tracking.py (simpletrack, ogr3mot-heuristic, ...) is only scored")
    parser.add_argument("--name", required=True, help="name of the recipe (cache folder under --out)")
    parser.add_argument("--track-config", type=Path, default=None,
                        help="pipeline YAML for tracking only (default: --config), e.g. other thresholds or "
                             "track score; with --models-of, the models of another recipe are tracked with it")
    parser.add_argument("--models-of", default=None, help="use the (cached) models of this recipe name")
    parser.add_argument("--out", type=Path, required=True, help="cache of models and scores")
    args = parser.parse_args(argv)

    splits_file = args.dataroot / args.version / "splits.json"
    held_out = write_fold_splits(splits_file, args.train_split, args.folds)
    learned = args.tracker == "ogr3mot-nmp"
    seeds = [int(s) for s in args.seeds.split(",")] if learned else [0]
    folder = args.out / args.name
    amota: Dict[int, List[float]] = {}
    class_amota: Dict[str, List[float]] = {}  # over folds and seeds where the class has ground truth
    ids: List[float] = []
    for seed in seeds:
        for k, split in enumerate(held_out):
            model = None
            if learned:
                model = args.out / (args.models_of or args.name) / f"fold{k}_s{seed}.pt"
                if not model.exists() and args.models_of:
                    raise SystemExit(f"{model} does not exist: run recipe {args.models_of} first")
                if not model.exists():
                    run([sys.executable, str(SCRIPTS / "train.py"), "--sequences", str(args.sequences),
                         "--split", split.replace("_heldout", "_train"), "--splits-file", str(splits_file),
                         "--config", str(args.config), "--seed", str(seed), "--out", str(model), *train_arguments])
            metrics = score(args, split, args.tracker, folder / f"eval_fold{k}_s{seed}", model)
            overall = metrics["overall"]
            amota.setdefault(seed, []).append(overall["amota"])
            ids.append(overall["ids"])
            for name, values in metrics["per_class"].items():
                if values["ids"] is not None:  # the devkit gives no IDS for a class without ground truth
                    class_amota.setdefault(name, []).append(values["amota"])
            print(f"{args.name} fold {k} seed {seed}: AMOTA {overall['amota']:.3f}, IDS {overall['ids']}")
    per_seed = [float(np.mean(v)) for v in amota.values()]
    summary = {"name": args.name, "tracker": args.tracker, "train_arguments": train_arguments, "folds": args.folds,
               "amota_per_seed_and_fold": {str(s): v for s, v in amota.items()},
               "amota_mean": float(np.mean(per_seed)), "amota_std_over_seeds": float(np.std(per_seed)),
               "amota_per_class": {c: float(np.mean(v)) for c, v in sorted(class_amota.items())},
               "ids_mean": float(np.mean(ids))}
    (folder / "summary.json").write_text(json.dumps(summary, indent=2))
    print(f"{args.name}: cross-validation AMOTA {summary['amota_mean']:.3f} ± {summary['amota_std_over_seeds']:.3f} "
          f"({len(seeds)} seed(s) x {args.folds} folds; per seed "
          f"{', '.join(f'{a:.3f}' for a in per_seed)}); "
          + ", ".join(f"{c} {a:.3f}" for c, a in summary["amota_per_class"].items())
          + f"; IDS {summary['ids_mean']:.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
