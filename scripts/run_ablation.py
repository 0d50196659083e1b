#!/usr/bin/env python3
"""Runs one row of the ablation table (the paper's Table 3) per call: trains the row's stage-one
model, for --stage two also its stage-two model (the same C++ tracker driven by the stage-one
model makes the training graphs), tracks the validation split with it and scores it with the
official devkit. Everything is cached under --out/<row>/: a call that finds a model or a score
skips that step, so the table fills up over several sessions, and --table prints what is there.

Rows (each a flag of train.py or a tracker config, never a code fork):
  full               the configuration under test (--iterations, default augmentation, focal loss)
  no_nmp             L = 0: no message passing
  no_edge_features   edge inputs zeroed (train.py --no-edge-features)
  no_node_features   node inputs zeroed (train.py --no-node-features)
  no_track_nodes     the MPN baseline (updater.matching: mpn; stage one only, as in the paper)
  naive_matching     the full row's models with updater.matching: naive (inference only)
  no_focal_loss      plain binary cross-entropy
  no_augmentation    graphs without the four augmentations

Example (KITTI, CPU):
  scripts/run_ablation.py --row full --stage two --sequences /tmp/kitti/sequences \\
      --splits-file /tmp/kitti/nuscenes/v1.0-kitti/splits.json --train-split kitti_train \\
      --val-split kitti_val --dataroot /tmp/kitti/nuscenes --version v1.0-kitti \\
      --config config/tracker_kitti.yaml --out /tmp/ablation
  scripts/run_ablation.py --table --out /tmp/ablation
Everything after -- goes to every row's train.py (a recipe other than the paper's, e.g.
-- --drop-track 0.5 --average-from 0.5); --track-config tracks with other rules than --config
(the rows' matching changes extend it).
Needs the bindings of a built workspace (source its devel/setup.bash) and OGR3MOT_WS for the CLI."""
import argparse
import json
import subprocess
import sys
from pathlib import Path
from typing import Dict, List

SCRIPTS = Path(__file__).resolve().parent
ROWS: Dict[str, dict] = {
    "full": {},
    "no_nmp": {"iterations": 0},
    "no_edge_features": {"train": ["--no-edge-features"]},
    "no_node_features": {"train": ["--no-node-features"]},
    "no_track_nodes": {"matching": "mpn", "stages": ("one",)},
    "naive_matching": {"matching": "naive", "models_of": "full"},
    "no_focal_loss": {"train": ["--no-focal-loss"]},
    "no_augmentation": {"graphs": ["--no-augmentation"]},
}
PAPER_ORDER = ["no_nmp", "no_edge_features", "no_node_features", "no_track_nodes", "naive_matching",
               "no_focal_loss", "no_augmentation", "full"]


def matching_config(base: Path, matching: str, path: Path) -> Path:
    """A pipeline YAML at path that extends the base config with another matching."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(f"extends: {base.resolve()}\nupdater:\n  matching: {matching}\n")
    return path


def run(command: List[str]) -> None:
    print("+", " ".join(command), flush=True)
    subprocess.run(command, check=True)


def train(args: argparse.Namespace, row: dict, config: Path, out: Path, driver: Path = None) -> None:
    if out.exists():
        print(f"cached: {out}")
        return
    command = [sys.executable, str(SCRIPTS / "train.py"), "--sequences", str(args.sequences), "--split",
               args.train_split, "--splits-file", str(args.splits_file), "--config", str(config), "--out", str(out),
               "--iterations", str(row.get("iterations", args.iterations)), "--epochs", str(args.epochs),
               "--device", args.device, "--seed", str(args.seed), *args.train_arguments, *row.get("train", []),
               *row.get("graphs", [])]
    if driver is not None:
        command += ["--driver-model", str(driver)]
    run(command)


def score(args: argparse.Namespace, config: Path, model: Path, out: Path) -> dict:
    metrics = out / "benchmark.json"
    if not metrics.exists():
        run([sys.executable, str(SCRIPTS / "benchmark_tracking.py"), "--sequences", str(args.sequences),
             "--dataroot", str(args.dataroot), "--version", args.version, "--split", args.val_split,
             "--config", str(config), "--trackers", "ogr3mot-nmp", "--model", str(model), "--jobs", "1",
             "--out", str(out)])
    return json.loads(metrics.read_text())["ogr3mot-nmp"]["overall"]


def run_row(args: argparse.Namespace) -> None:
    row = ROWS[args.row]
    folder = args.out / args.row
    config = args.track_config or args.config
    training_config = args.config
    if "matching" in row:
        config = matching_config(config, row["matching"], folder / f"track_{row['matching']}.yaml")
        if "models_of" not in row:  # its training graphs are built with the same matching
            training_config = matching_config(args.config, row["matching"], folder / f"train_{row['matching']}.yaml")
    models = args.out / row.get("models_of", args.row)
    stages = [s for s in ("one", "two")
              if s in row.get("stages", ("one", "two")) and (s == "one" or args.stage == "two")]
    for stage in stages:
        model = models / f"stage_{stage}.pt"
        train(args, ROWS[row.get("models_of", args.row)], training_config, model,
              driver=models / "stage_one.pt" if stage == "two" else None)
        overall = score(args, config, model, folder / f"eval_stage_{stage}")
        print(f"{args.row} stage {stage}: AMOTA {overall['amota']:.3f}, IDS {overall['ids']}")


def table(out: Path) -> str:
    lines = ["| row | offline (stage one) AMOTA / IDS | two-stage AMOTA / IDS |", "|---|---|---|"]
    for name in PAPER_ORDER:
        cells = []
        for stage in ("one", "two"):
            path = out / name / f"eval_stage_{stage}" / "benchmark.json"
            if path.exists():
                overall = json.loads(path.read_text())["ogr3mot-nmp"]["overall"]
                cells.append(f"{overall['amota']:.3f} / {overall['ids']:.0f}")
            else:
                cells.append("n/a" if name == "no_track_nodes" and stage == "two" else "not run")
        lines.append(f"| {name.replace('_', ' ')} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def main() -> int:
    argv = sys.argv[1:]
    train_arguments = argv[argv.index("--") + 1:] if "--" in argv else []
    argv = argv[:argv.index("--")] if "--" in argv else argv
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--row", choices=sorted(ROWS), help="the row to run")
    parser.add_argument("--stage", choices=["one", "two"], default="two", help="two: offline and two-stage")
    parser.add_argument("--table", action="store_true", help="print the table of what --out holds")
    parser.add_argument("--out", type=Path, required=True, help="cache of models and scores")
    parser.add_argument("--sequences", type=Path, help="folder of sequence files")
    parser.add_argument("--splits-file", type=Path, help="splits.json naming each split's scenes")
    parser.add_argument("--train-split", help="training split")
    parser.add_argument("--val-split", help="split to score")
    parser.add_argument("--dataroot", type=Path, help="nuScenes-schema ground truth of the val split")
    parser.add_argument("--version", help="its table folder, e.g. v1.0-kitti")
    parser.add_argument("--config", type=Path, help="pipeline YAML of the full configuration")
    parser.add_argument("--track-config", type=Path, default=None,
                        help="pipeline YAML for tracking only (default: --config)")
    parser.add_argument("--iterations", type=int, default=2, help="L of every row but no_nmp")
    parser.add_argument("--epochs", type=int, default=4, help="epochs per stage")
    parser.add_argument("--device", default="cpu", help="training device")
    parser.add_argument("--seed", type=int, default=0, help="seed of augmentation, shuffling and weights")
    args = parser.parse_args(argv)
    args.train_arguments = train_arguments
    if args.row:
        missing = [n for n in ("sequences", "splits_file", "train_split", "val_split", "dataroot", "version", "config")
                   if getattr(args, n) is None]
        if missing:
            parser.error("a row needs --" + ", --".join(m.replace("_", "-") for m in missing))
        run_row(args)
    if args.table or not args.row:
        text = table(args.out)
        (args.out / "table.md").write_text(text)
        print(text, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
