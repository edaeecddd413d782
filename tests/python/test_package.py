"""The Python package against the program: the quick start run from Python writes the run file the
command line writes, the specimen's arrays are the ones `kolsky specimen` exports, values override
as --set does, bad input raises InputError, progress reaches a callable, Ctrl-C stops a run with a
checkpoint that resume=True goes on from, a sweep runs its cases with the program, and the DIF
example draws its figure.
Run by ctest with the build's package on PYTHONPATH: test_package.py SOURCE_DIR KOLSKY_PROGRAM WORK_DIR"""
import csv
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
import unittest

import h5py
import numpy

import kolsky

SOURCE, PROGRAM, WORK = sys.argv[1:4]
QUICKSTART = os.path.join(SOURCE, "cases/quickstart.toml")
SMALL = os.path.join(SOURCE, "cases/compression/small-2d.toml")


def same_datasets(a, b, skip=("/pipeline",)):
    """The datasets of two run files that differ (by path), and how many were compared."""
    differ, compared = [], 0
    with h5py.File(a, "r", locking=False) as fa, h5py.File(b, "r", locking=False) as fb:
        def visit(name, node):
            nonlocal compared
            if not isinstance(node, h5py.Dataset) or any(name.startswith(s.lstrip("/")) for s in skip):
                return
            compared += 1
            if name not in fb or not numpy.array_equal(node[()], fb[name][()]):
                differ.append(name)
        fa.visititems(visit)
    return differ, compared


def table(path):
    """The rows of a CSV that kolsky wrote ('#' lines are comments)."""
    with open(path) as f:
        return list(csv.DictReader(l for l in f if not l.startswith("#")))


class Package(unittest.TestCase):
    def test_quickstart_from_python_writes_the_command_lines_run_file(self):
        cli, py = os.path.join(WORK, "quick-cli"), os.path.join(WORK, "quick-py")
        subprocess.run([PROGRAM, "run", QUICKSTART, "-o", cli, "-q"], check=True, capture_output=True)
        lines = []
        result = kolsky.run(QUICKSTART, py, progress=lines.append)
        self.assertEqual(result.meta["status"], "completed")
        self.assertTrue(any("specimen" in l for l in lines))  # the header reached the callable
        self.assertIn("run completed", result.account)
        differ, compared = same_datasets(os.path.join(cli, "run.h5"), result.path)
        self.assertGreater(compared, 20)
        self.assertEqual(differ, [])
        with open(os.path.join(cli, "series.csv")) as a, open(os.path.join(py, "series.csv")) as b:
            self.assertEqual(a.read(), b.read())
        # The series as a DataFrame, the summary and a snapshot as the file holds them.
        frame = result.series
        self.assertEqual(len(frame), result.shape("/series/stress")[0])
        numpy.testing.assert_array_equal(result.read("/series/stress", numpy.s_[:10]), frame["stress"][:10])
        # The peak is tracked every step, the series sampled: its largest stress is at most the peak.
        self.assertEqual(result.summary["strength_Pa"], result.meta["peak_stress_Pa"])
        self.assertLessEqual(frame["stress"].max(), result.summary["strength_Pa"])
        self.assertIn("initial", result.snapshots())
        self.assertEqual(result.snapshot("initial")["position"].shape, (result.meta["particles"], 3))
        # The other commands' tables: `kolsky fragments` of its end, as kolsky.RunFile(...).table.
        subprocess.run([PROGRAM, "fragments", result.path, "-o", os.path.join(py, "fragments")], check=True, capture_output=True)
        pieces = kolsky.RunFile(os.path.join(py, "fragments.h5")).table("/fragments")
        self.assertEqual(set(pieces.columns), {"mass", "size", "aspect_ratio", "holds_aggregate", "particles"})
        self.assertEqual(pieces.particles.sum(), result.meta["particles"])  # every sphere in one fragment
        curve = kolsky.RunFile(os.path.join(py, "fragments.h5")).table("/fragments", ["sieve", "passing_by_mass"])
        self.assertTrue((numpy.diff(curve.passing_by_mass) >= 0).all())

    def test_the_specimens_arrays_are_what_kolsky_specimen_exports(self):
        out = os.path.join(WORK, "specimen")
        subprocess.run([PROGRAM, "specimen", SMALL, "-o", out], check=True, capture_output=True)
        s = kolsky.Scene(SMALL).specimen()
        rows = table(os.path.join(out, "spheres.csv"))
        self.assertEqual(len(s), len(rows))
        numpy.testing.assert_array_equal(s.radius, [float(r["r"]) for r in rows])
        numpy.testing.assert_array_equal(s.position[:, 0], [float(r["x"]) for r in rows])
        self.assertEqual([s.phase_names[p] for p in s.phase], [r["phase"] for r in rows])
        bonds = table(os.path.join(out, "bonds.csv"))
        numpy.testing.assert_array_equal(s.bond_pairs, [[int(b["i"]), int(b["j"])] for b in bonds])
        numpy.testing.assert_array_equal(s.bond_initial_overlap, [float(b["U_0_m"]) for b in bonds])
        self.assertEqual([s.interface_names[k] for k in s.bond_interface], [b["interface"] for b in bonds])
        for array, column in (("bond_k_n", "k_n_N_per_m"), ("bond_k_s", "k_s_N_per_m"), ("bond_tensile_strength", "tensile_strength_N"),
                              ("bond_cohesion", "cohesion_N"), ("bond_tan_friction", "tan_friction")):
            numpy.testing.assert_array_equal(getattr(s, array), [float(b[column]) for b in bonds])

    def test_values_override_the_scene_as_set_does_and_bad_ones_raise_input_error(self):
        scene = kolsky.Scene(QUICKSTART, {"stop.strain": 0.002, "output.snapshots": True}, platen__strain_rate="1000 1/s")
        self.assertEqual(scene.overrides, ["stop.strain=0.002", "output.snapshots=true", "platen.strain_rate=1000 1/s"])
        fast = kolsky.Scene(QUICKSTART).set(platen__strain_rate="1000 1/s")
        result = fast.run(os.path.join(WORK, "fast"), progress=False)
        self.assertIn("platen.strain_rate=1000 1/s", result.meta["overrides"])
        self.assertAlmostEqual(result.summary["rate_per_s"], 1000.0, delta=1e-6)
        with self.assertRaises(kolsky.InputError) as e:
            kolsky.Scene(QUICKSTART, platen__strain_rate="fast").run(os.path.join(WORK, "bad"), progress=False)
        self.assertIn("platen.strain_rate", str(e.exception))
        self.assertFalse(os.path.exists(os.path.join(WORK, "bad", "run.h5")))

    def test_ctrl_c_stops_a_run_with_a_checkpoint_that_resume_goes_on_from(self):
        out = os.path.join(WORK, "interrupted")
        slow = kolsky.Scene(SMALL, platen__strain_rate="2 1/s", checkpoint__every_steps=100000)
        timer = threading.Timer(1.0, os.kill, (os.getpid(), signal.SIGINT))
        timer.start()
        with self.assertRaises(KeyboardInterrupt):
            slow.run(out, progress=False)
        timer.cancel()
        self.assertTrue(any(f.startswith("checkpoint") for f in os.listdir(out)), os.listdir(out))
        # Python's own Ctrl-C handling is back: a SIGINT now is Python's KeyboardInterrupt.
        with self.assertRaises(KeyboardInterrupt):
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(5)
        done = slow.run(out, resume=True, progress=False)
        self.assertEqual(done.meta["status"], "completed")
        self.assertIn("after resuming at step", done.account)

    def test_a_sweep_from_python_runs_its_cases_with_the_program(self):
        out, path = os.path.join(WORK, "sweep"), os.path.join(WORK, "sweep.toml")
        with open(path, "w") as f:
            f.write(f'[sweep]\nbase = "{QUICKSTART}"\noutput = "{out}"\nparallel_runs = 2\nreport = false\n'
                    '[vary.rate]\nkey = "platen.strain_rate"\nvalues = ["100 1/s", "1000 1/s"]\n')
        self.assertEqual(kolsky.sweep(path), 0)
        cases = sorted(os.listdir(os.path.join(out, "cases")))
        runs = [kolsky.RunFile(os.path.join(out, "cases", c)) for c in cases if os.path.isdir(os.path.join(out, "cases", c))]
        self.assertEqual(len(runs), 2)
        self.assertEqual([r.meta["status"] for r in runs], ["completed"] * 2)
        table = kolsky.dif(runs)
        self.assertEqual(sorted(table.rate_per_s.round()), [100.0, 1000.0])

    def test_the_dif_example_draws_its_figure(self):
        out = os.path.join(WORK, "dif")
        example = os.path.join(SOURCE, "python/examples/dif_figure.py")
        subprocess.run([sys.executable, example, SMALL, out], check=True, capture_output=True, env=os.environ)
        self.assertGreater(os.path.getsize(os.path.join(out, "dif.png")), 10000)
        table = kolsky.dif([os.path.join(out, f"rate-{r}") for r in (1, 10, 100)])
        self.assertEqual(list(table.rate_per_s.round()), [1.0, 10.0, 100.0])
        self.assertEqual(table.dif[0], 1.0)  # the reference is the slowest run
        # fib MC2010 in compression (eq. 5.1-110): (rate / 30e-6)^0.014 up to 30 1/s, 0.012 (rate / 30e-6)^(1/3)
        # above; the table's values are relative to the reference's rate, 1 1/s.
        at = lambda rate: (rate / 30e-6) ** 0.014 if rate <= 30 else 0.012 * (rate / 30e-6) ** (1 / 3)
        self.assertAlmostEqual(kolsky.code_dif("mc2010", 300), at(300), places=12)
        self.assertAlmostEqual(table.mc2010[2], at(100) / at(1), places=9)
        # `kolsky dif`'s file holds the same table.
        runs = [os.path.join(out, f"rate-{r}", "run.h5") for r in (1, 10, 100)]
        subprocess.run([PROGRAM, "dif", *runs, "-o", os.path.join(out, "table")], check=True, capture_output=True)
        written = kolsky.RunFile(os.path.join(out, "table.h5")).table("/dif")
        numpy.testing.assert_allclose(written.dif, table.dif, rtol=1e-12)
        self.assertEqual(list(written.label), list(table.label))


if __name__ == "__main__":
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    unittest.main(argv=sys.argv[:1], verbosity=2)
