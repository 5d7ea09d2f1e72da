"""How the Python parts of tests/bench/*.sh time a program: one process run
at a time, wall seconds around it; and the "seconds S" line the
tests/bench/blender_*.py scripts print for Blender's operator alone.
Imported from the scripts' here-documents (sys.path gets tests/bench)."""
import subprocess
import time


def timed(command):
    """Runs command (a list); returns (standard output, wall seconds).
    Raises RuntimeError with the command's start and the end of its
    standard error when it fails."""
    start = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(command[:3])}: {done.stderr.strip()[-300:]}")
    return done.stdout, time.perf_counter() - start


def printed_seconds(stdout):
    """S from the "seconds S" line of a blender_*.py script's output."""
    return float(next(line.split()[1] for line in stdout.splitlines() if line.startswith("seconds ")))
