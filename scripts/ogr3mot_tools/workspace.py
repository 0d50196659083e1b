"""Where the built programs are: the catkin workspace of scripts/build_workspace.sh."""
import os
from pathlib import Path


def workspace_binary(name: str) -> Path:
    """devel/lib/ogr3mot/<name> of $OGR3MOT_WS (default /tmp/ogr3mot_ws-<uid>, as the scripts build it)."""
    workspace = Path(os.environ.get("OGR3MOT_WS", f"/tmp/ogr3mot_ws-{os.getuid()}"))
    return workspace / "devel" / "lib" / "ogr3mot" / name
