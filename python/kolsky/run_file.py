"""A run file (run.h5, docs/output.md) read with h5py: metadata and the summary as dicts, the series
and any table as pandas DataFrames, and any dataset as a numpy array when asked for, not before.
The other commands' HDF5 files (DIF tables, fragments) read the same way."""
import os

import h5py
import numpy


def _text(value):
    return value.decode() if isinstance(value, bytes) else value


def _attributes(node):
    return {key: _text(value.item() if isinstance(value, numpy.ndarray) and value.size == 1 else value)
            for key, value in node.attrs.items()}


class RunFile:
    """run.h5 of a run (a path to the file or to its directory). The file is opened for each read and
    closed after it (so the program, a sweep or the DIF table can open it meanwhile), and reads only
    what is asked for: `run["/particles/radius"]` one dataset, `run.read(path, rows)` a slice of one."""

    def __init__(self, path, account=""):
        path = os.fspath(path)
        self.path = os.path.join(path, "run.h5") if os.path.isdir(path) else path
        self.account = account
        if not h5py.is_hdf5(self.path):
            raise OSError(f"{self.path}: not a run file (HDF5)")

    def _open(self):
        return h5py.File(self.path, "r", locking=False)

    def __repr__(self):
        return f"<kolsky.RunFile {self.path}: {self.meta.get('status', '?')}>"

    def read(self, path, selection=()):
        """The dataset at `path`, or the part `selection` picks (numpy.s_[:1000] for its first rows)."""
        with self._open() as f:
            return f[path][selection]

    def __getitem__(self, path):
        return self.read(path)

    def __contains__(self, path):
        with self._open() as f:
            return path in f

    def shape(self, path):
        with self._open() as f:
            return f[path].shape

    def keys(self, group="/"):
        with self._open() as f:
            return list(f[group].keys())

    def _attributes(self, group):
        with self._open() as f:
            return _attributes(f[group]) if group in f else {}

    @property
    def meta(self):
        """/meta's attributes: the run's status, scene, overrides, build, the loading's results."""
        return self._attributes("/meta")

    @property
    def scene_text(self):
        with self._open() as f:
            return _text(f["/meta/scene"][()]) if "/meta/scene" in f else ""

    @property
    def summary(self):
        """/summary: the strength, the rate and the judgement of what the run measured."""
        return self._attributes("/summary")

    def series_columns(self):
        return self.keys("/series")

    def units(self):
        """Each series column's unit."""
        with self._open() as f:
            return {k: _text(d.attrs.get("unit", "")) for k, d in f["/series"].items()}

    def series_array(self, *columns):
        """Columns of /series as numpy arrays (all, if none are named), in a dict."""
        with self._open() as f:
            names = columns or list(f["/series"].keys())
            return {name: f["/series"][name][()] for name in names}

    @property
    def series(self):
        """/series as a pandas DataFrame, one column per dataset (docs/output.md)."""
        import pandas
        return pandas.DataFrame(self.series_array())

    def table(self, group, columns=None):
        """The 1D datasets of `group` as a pandas DataFrame: the named `columns`, or all those of the
        length most of them share. Reads the tables other commands write as well: a DIF table's
        "/dif" (kolsky dif, a sweep's dif.h5), `kolsky fragments`' "/fragments" (per fragment; its
        curve is columns=["sieve", "passing_by_mass", "passing_by_number"])."""
        import pandas
        with self._open() as f:
            g = f[group]
            if columns is None:
                one_d = {k: d.shape[0] for k, d in g.items() if isinstance(d, h5py.Dataset) and len(d.shape) == 1}
                lengths = list(one_d.values())
                common = max(set(lengths), key=lengths.count) if lengths else 0
                columns = [k for k, n in one_d.items() if n == common]
            data = {}
            for name in columns:
                values = g[name][()]
                data[name] = [_text(v) for v in values] if values.dtype.kind in "OS" else values
            return pandas.DataFrame(data)

    def _group(self, path):
        with self._open() as f:
            group = f[path]
            out = {key: group[key][()] for key in group.keys() if isinstance(group[key], h5py.Dataset)}
            out.update(_attributes(group))
            return out

    def snapshots(self):
        """The names of the snapshots (initial, end, peak, strain-<value>, ...)."""
        return self.keys("/snapshots") if "/snapshots" in self else []

    def snapshot(self, name):
        """One snapshot's arrays (position, velocity, ..., bond_failure) and attributes, in a dict."""
        return self._group("/snapshots/" + name)

    def particles(self):
        """The final state's per-sphere arrays and the phase names, in a dict."""
        return self._group("/particles")

    def bonds(self):
        """The bonds: particles (M x 2), interface, failure_mode, step_broken, initial_overlap, and
        the interface names, in a dict."""
        return self._group("/bonds")
