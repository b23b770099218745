"""The gouge Python package against real runs: a short sheared layer run by
the gouge binary (GOUGE_BIN), read back and plotted.

    GOUGE_BIN=build/bin/gouge PYTHONPATH=python /usr/bin/python3 -m unittest discover -s python/tests
"""
import os
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

import gouge
import gouge.plot

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BIN = os.environ.get("GOUGE_BIN", os.path.join(ROOT, "build", "bin", "gouge"))


class ALayerRun(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.path = os.path.join(cls.tmp.name, "layer.h5")
        subprocess.run([BIN, "run", os.path.join(ROOT, "scenes/shear_basic.yaml"), "--quiet", "-o", cls.path,
                        "--set", "run.steps=3000", "--set", "output.writers=[]", "--set", "output.snapshot_every=1000"],
                       check=True)
        cls.out = gouge.open(cls.path)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_series_are_the_files_arrays(self):
        s = self.out.series
        with h5py.File(self.path, "r") as f:
            self.assertEqual(sorted(s), sorted(f["series"]))
            for k in ("friction", "shear_strain", "volume_strain", "time"):
                self.assertTrue(np.array_equal(s[k], f["series"][k][:], equal_nan=True), k)
        self.assertEqual(len(s["friction"]), len(s["time"]))
        self.assertEqual(self.out.units()["time"], "s")
        self.assertEqual(self.out.status, "finished")

    def test_parameters_derived_and_scene(self):
        p = self.out.parameters
        self.assertEqual(p["engines"]["newton"]["damping"], 0.02)
        self.assertEqual(p["engines"]["cundall_strack"]["friction"], 0.3)
        d = self.out.derived
        self.assertAlmostEqual(d["dt/dt_crit"], 0.5, places=6)
        self.assertIn("stiffness_number", d)
        self.assertIn("shear_basic", self.out.scene_text + self.out.attrs["scene_path"])
        self.assertIn("engines", self.out.scene_resolved)

    def test_snapshots_in_uid_order_with_contacts(self):
        self.assertEqual(self.out.snapshot_count, 4)  # steps 0, 1000, 2000, 3000
        last = self.out.snapshot(-1)
        self.assertEqual(last["step"], 3000)
        self.assertTrue(np.array_equal(last["uid"], np.arange(len(last["x"]))))
        gouge_mask = last.group_mask("gouge")
        self.assertEqual(gouge_mask.sum() + last.group_mask("top_wall").sum() + last.group_mask("bottom_wall").sum(),
                         len(last["x"]))
        self.assertGreater((last["contacts"]["real"] > 0).sum(), len(last["x"]))  # a dense packing
        self.assertEqual([s["step"] for s in self.out.snapshots()], [0, 1000, 2000, 3000])
        with self.assertRaises(KeyError):
            last.group_mask("no_such_group")

    def test_block_mean(self):
        x = np.repeat(np.arange(10.0), 5)  # block means 0..9
        m, se = gouge.block_mean(x)
        self.assertAlmostEqual(m, 4.5)
        self.assertAlmostEqual(se, np.std(np.arange(10.0), ddof=1) / np.sqrt(10))
        self.assertTrue(np.isnan(gouge.block_mean([1.0, 2.0])[1]))

    def test_plots_are_written_and_not_blank(self):
        import matplotlib.image as mpimg
        for args, name in (([self.path], "series.png"), ([self.path, "friction", "--against", "time"], "time.png"),
                           (["--particles", self.path], "particles.png")):
            out = os.path.join(self.tmp.name, name)
            self.assertEqual(gouge.plot.main(args + ["-o", out]), 0)
            img = mpimg.imread(out)
            self.assertGreater(img.shape[0] * img.shape[1], 10000, name)
            self.assertGreater(float(np.std(img[..., :3])), 0.05, name)  # not a blank canvas
        with self.assertRaises(SystemExit):
            gouge.plot.main([self.path, "no_such_series", "-o", os.path.join(self.tmp.name, "x.png")])
        # Through the runner: `gouge plot` finds the package and runs it.
        out = os.path.join(self.tmp.name, "runner.png")
        env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
        r = subprocess.run([BIN, "plot", self.path, "volume_strain", "-o", out], env=env, capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(os.path.getsize(out) > 10000)

    def test_the_validation_reader_is_this_package(self):
        sys.path.insert(0, os.path.join(ROOT, "validation", "lib"))
        import gouge_h5
        self.assertIs(gouge_h5.block_mean, gouge.block_mean)
        self.assertEqual(gouge_h5.snapshot(self.path, -1)["step"], 3000)
        self.assertTrue(np.array_equal(gouge_h5.series(self.path)["friction"], self.out.series["friction"],
                                       equal_nan=True))


class NotAnOutput(unittest.TestCase):
    def test_a_file_that_is_not_an_output_is_refused(self):
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "x.h5")
            with h5py.File(p, "w") as f:
                f["a"] = [1]
            with self.assertRaises(ValueError):
                gouge.open(p)


if __name__ == "__main__":
    unittest.main()
