"""The figures and report of a run directory: those of `wheelsoil plot DIR`, which runs
scripts/plot_run.py on the files the run wrote."""
import subprocess

from . import _paths


def draw(directory):
    """Draws DIR/figures/*.png and DIR/report.html; raises RuntimeError when the plot fails (the
    run's other outputs are complete)."""
    done = subprocess.run([_paths.PROGRAM, "plot", str(directory), "--quiet"], check=False)
    if done.returncode != 0:
        raise RuntimeError(f"`wheelsoil plot {directory}` failed (exit status {done.returncode}); "
                           "the run's other outputs are complete")
