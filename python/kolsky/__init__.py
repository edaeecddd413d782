"""Kolsky from Python: scenes, specimens, runs, sweeps and their results.

    import kolsky
    scene = kolsky.Scene("cases/compression/small-2d.toml", platen__strain_rate="100 1/s")
    result = scene.run("out/small-100")          # a RunFile; Ctrl-C stops it with a checkpoint
    result.series[["strain", "stress"]]          # pandas DataFrame of /series
    kolsky.dif(["out/small-10/run.h5", "out/small-100/run.h5"])

The engine is the program's (the compiled part, kolsky._kolsky); results are the run files it writes
(docs/output.md), read with h5py without loading more than is asked for (kolsky.RunFile).
"""
import os
import shutil
import signal

from . import _kolsky
from ._kolsky import InputError
from .run_file import RunFile

__version__ = _kolsky.version
__all__ = ["Scene", "Specimen", "RunFile", "RunStopped", "run", "sweep", "dif", "code_dif", "InputError"]


class RunStopped(RuntimeError):
    """A run or sweep that did not complete: `status` is the program's exit status (1 output failed,
    3 stopped by the watchdog or an interrupt, which leaves a checkpoint to resume from), `result`
    the run file with what was recorded until then (or None)."""

    def __init__(self, message, status, result=None):
        super().__init__(message)
        self.status, self.result = status, result


def _overrides(values):
    """--set KEY=VALUE lines from keyword or dict values: platen__strain_rate="10 1/s" is
    platen.strain_rate (a double underscore for each dot), numbers and booleans as TOML writes them."""
    out = []
    for key, value in values.items():
        if isinstance(value, bool):
            text = "true" if value else "false"
        elif isinstance(value, (int, float)):
            text = repr(value)
        elif isinstance(value, (list, tuple)):
            text = "[" + ", ".join(f'"{v}"' if isinstance(v, str) else repr(v) for v in value) + "]"
        else:
            text = str(value)
        out.append(f"{key.replace('__', '.')}={text}")
    return out


class Specimen:
    """A scene's specimen as the run would build it, rows in specimen order (the particle ids of
    run.h5): position (N x 3, m), radius (m), phase and clump (-1: none) per sphere; per bond its
    pair of rows, interface, initial overlap U_0 (m), failure mode (0 intact, 3 cut by a notch) and
    law values (bond_k_n, bond_k_s in N/m, bond_tensile_strength, bond_cohesion in N,
    bond_tan_friction: its own, or its interface's); the names of the phases and interfaces, and the
    specimen report."""

    def __init__(self, arrays):
        for key, value in arrays.items():
            setattr(self, key, value)

    def __len__(self):
        return len(self.radius)

    def __repr__(self):
        return f"<kolsky.Specimen: {len(self)} spheres, {len(self.bond_interface)} bonds, {self.dimension}D>"


class Scene:
    """A scene file with values over its own (the --set of the command line): keyword arguments with
    a double underscore for each dot of the key, or a dict of dotted keys in `values`."""

    def __init__(self, path, values=None, **keys):
        self.path = os.fspath(path)
        self.values = dict(values or {})
        self.values.update({k.replace("__", "."): v for k, v in keys.items()})

    def set(self, values=None, **keys):
        """A new Scene with these values over this one's."""
        merged = dict(self.values)
        merged.update(values or {})
        merged.update({k.replace("__", "."): v for k, v in keys.items()})
        return Scene(self.path, merged)

    @property
    def overrides(self):
        return _overrides(self.values)

    def specimen(self):
        """Builds the specimen (generated or imported, mesostructure, bonds) as numpy arrays."""
        return Specimen(_kolsky.specimen(self.path, self.overrides))

    def run(self, output_dir, threads=0, resume=False, progress=True):
        """Runs the scene as `kolsky run SCENE -o OUTPUT_DIR` does; see kolsky.run."""
        return run(self, output_dir, threads=threads, resume=resume, progress=progress)

    def __repr__(self):
        return f"<kolsky.Scene {self.path} {self.overrides}>"


def run(scene, output_dir, threads=0, resume=False, progress=True):
    """Runs a scene (a Scene, or a path) into `output_dir` and returns its RunFile.

    progress: True prints the program's header and progress line; a callable receives each line
    instead; False is silent. The run's account (what `kolsky run` prints at the end) is the
    RunFile's `account`. Ctrl-C stops the run between steps as it stops the program: what was
    recorded is written, a checkpoint is left (resume=True goes on from it), and KeyboardInterrupt
    is raised. Bad input raises kolsky.InputError; a run that stops otherwise raises RunStopped."""
    if not isinstance(scene, Scene):
        scene = Scene(scene)
    account, messages = [], []
    show = (lambda line: print(line, flush=True)) if progress is True else progress if callable(progress) else None

    def on_message(line):
        messages.append(line)
        if show:
            show(line)

    status, stopped_by = _kolsky.run(scene.path, os.fspath(output_dir), scene.overrides, threads, resume, progress is False,
                                     account.append, on_message)
    path = os.path.join(os.fspath(output_dir), "run.h5")
    result = RunFile(path, account="\n".join(account)) if status != 2 and os.path.exists(path) else None
    if status == 0:
        return result
    errors = "\n".join(line for line in messages if line.startswith("kolsky:"))
    if status == 2:
        raise InputError(errors or f"{scene.path}: bad input")
    if stopped_by == signal.SIGINT:
        raise KeyboardInterrupt(f"{scene.path}: stopped by Ctrl-C; what was recorded is in {output_dir}, with a "
                                "checkpoint to go on from (resume=True)")
    raise RunStopped(f"{scene.path}: the run did not complete (exit status {status}){': ' + errors if errors else ''}",
                     status, result)


def _program():
    """The kolsky program a sweep runs each case with: the one installed with the package, the build
    tree's, or the one on PATH."""
    here = os.path.join(os.path.dirname(__file__), "bin", "kolsky")
    for candidate in (here, _kolsky.build_program):
        if candidate and os.access(candidate, os.X_OK):
            return candidate
    found = shutil.which("kolsky")
    if not found:
        raise FileNotFoundError("the kolsky program was found neither beside the package nor on PATH")
    return found


def sweep(path, parallel_runs=0, threads_per_run=0):
    """Runs a sweep file as `kolsky sweep` does (its cases, its tables); returns the exit status
    (0 all completed, 3 some stopped). Bad input raises kolsky.InputError."""
    status, stopped_by = _kolsky.sweep(os.fspath(path), parallel_runs, threads_per_run, _program())
    if status == 2:
        raise InputError(f"{path}: bad sweep file (see the messages above)")
    if stopped_by == signal.SIGINT:
        raise KeyboardInterrupt(f"{path}: sweep stopped by Ctrl-C; run it again to go on with the cases left")
    return status


def dif(runs, reference=None, f_cm="45 MPa"):
    """The DIF table of runs (RunFiles, run.h5 paths or their directories) against a reference run
    (default: the slowest quasi-static one), with the CEB-FIP MC1990 and fib MC2010 values at each
    rate (normalised at the reference's rate), as a pandas DataFrame (or a dict of lists without
    pandas). f_cm: MC1990's quasi-static strength, in Pa or as text ("45 MPa")."""
    files = [_run_path(r) for r in runs]
    ref = "" if reference is None else _run_path(reference)
    table = _kolsky.dif(files, ref, _pascal(f_cm))
    columns = {k: table[k] for k in ("run", "label", "rate_per_s", "strength_Pa", "dif", "mc1990", "mc2010", "extrapolated",
                                     "apparent", "apparent_reason")}
    try:
        import pandas
    except ImportError:
        return columns
    frame = pandas.DataFrame(columns)
    frame.attrs.update(reference=table["reference"], kind=table["kind"], left_out=list(table["left_out"]))
    return frame


def _run_path(run):
    """run.h5 of a RunFile, a run directory or a run file."""
    if isinstance(run, RunFile):
        return run.path
    run = os.fspath(run)
    return os.path.join(run, "run.h5") if os.path.isdir(run) else run


def code_dif(code, rate_per_s, kind="compression", f_cm="45 MPa"):
    """A design code's DIF at a strain rate: code "mc1990", "mc2010" or "malvar_ross" (tension),
    relative to the code's quasi-static 30e-6 1/s."""
    return _kolsky.code_dif(code, kind, float(rate_per_s), _pascal(f_cm))


def _pascal(value):
    if isinstance(value, (int, float)):
        return float(value)
    number, _, unit = str(value).strip().partition(" ")
    factor = {"": 1.0, "Pa": 1.0, "kPa": 1e3, "MPa": 1e6, "GPa": 1e9}.get(unit.strip())
    if factor is None:
        raise InputError(f'f_cm "{value}": expected a pressure in Pa, kPa, MPa or GPa')
    return float(number) * factor
