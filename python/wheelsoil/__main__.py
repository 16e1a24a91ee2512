"""`python3 -m wheelsoil sweep SCENARIO --set KEY=V1,V2 ... [-o DIR] [--scheduler ADDRESS]`: a
parameter study by wheelsoil.sweep, as `wheelsoil sweep --scheduler` starts it (docs/python.md).
Exit status: 0 when every variant completed, 1 when any did not, 2 for bad input."""
import argparse
import sys

from . import _wheelsoil
from .study import StudyError, sweep, split_sets


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m wheelsoil")
    commands = parser.add_subparsers(dest="command", required=True)
    p = commands.add_parser("sweep", help="a parameter study (docs/python.md)")
    p.add_argument("scenario")
    p.add_argument("--set", dest="sets", action="append", default=[], metavar="KEY=VALUES")
    p.add_argument("-o", "--output", dest="directory", default=None)
    p.add_argument("--scheduler", default=None, metavar="ADDRESS")
    p.add_argument("--overwrite", action="store_true")
    p.add_argument("--resume", action="store_true")
    p.add_argument("-q", "--quiet", action="store_true")
    args = parser.parse_args(argv)
    try:
        axes, plain = split_sets(args.sets)
        client = None
        if args.scheduler:
            try:
                from distributed import Client
            except ImportError:
                print("wheelsoil sweep: error: --scheduler needs Dask's distributed module "
                      "(Debian: apt-get install python3-distributed)", file=sys.stderr)
                return 2
            try:
                client = Client(args.scheduler, timeout="15s")
            except OSError as e:
                print(f"wheelsoil sweep: error: cannot reach the Dask scheduler at {args.scheduler}: {e}",
                      file=sys.stderr)
                return 2
        directory = args.directory or f"out/sweep/{__import__('pathlib').Path(args.scenario).stem}"
        table = sweep(args.scenario, axes, overrides=plain, client=client, directory=directory,
                      overwrite=args.overwrite, resume=args.resume, quiet=args.quiet, as_dataframe=False)
    except (_wheelsoil.InputError, StudyError) as e:
        print(f"wheelsoil sweep: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("wheelsoil sweep: interrupted", file=sys.stderr)
        return 1
    completed = sum(1 for row in table if row["status"] == "completed")
    if not args.quiet:
        print(f"wheelsoil sweep: {completed} of {len(table)} variants completed; table {directory}/sweep.csv")
    return 0 if completed == len(table) else 1


if __name__ == "__main__":
    sys.exit(main())
