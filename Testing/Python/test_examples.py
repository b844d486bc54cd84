"""The Python examples run as docs/user-guide.md says (on the real data when present)."""
import os
import subprocess
import sys
import tempfile
import unittest

from toporoot_testing import require_data, run_tests

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "Examples", "Python")


class ExamplesTest(unittest.TestCase):
    def run_example(self, *args):
        p = subprocess.run([sys.executable, os.path.join(EXAMPLES, args[0]), *args[1:]],
                           capture_output=True, text=True, timeout=600)
        self.assertEqual(p.returncode, 0, p.stderr)
        return p.stdout

    def test_a_python_without_vtk_is_told_which_to_use(self):
        # -S: no site packages, so no ParaView VTK; the package's own folder is on PYTHONPATH.
        p = subprocess.run([sys.executable, "-S", "-c", "import toporoot"], capture_output=True, text=True,
                           timeout=60)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("toporoot needs ParaView's VTK", p.stderr)
        self.assertIn("/usr/bin/python3", p.stderr)

    def test_betti_of_image(self):
        out = self.run_example("betti_of_image.py", require_data("volumes", "ironProt.vtk"), "128")
        self.assertIn("Beta0 = 19", out)

    def test_nested_level_sets(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = self.run_example("nested_level_sets.py", require_data("volumes", "HeadMRVolume.mhd"),
                                   "50", "80", "110", os.path.join(tmp, "nest.vti"))
            self.assertIn("shape 1: Betti 91/109/3 -> 1/0/0", out)
            self.assertIn("shape total: Betti 195/715/262 ->", out)
            self.assertTrue(os.path.exists(os.path.join(tmp, "nest.vti")))

    def test_root_pipeline(self):
        with tempfile.TemporaryDirectory() as tmp:
            prefix = os.path.join(tmp, "iron")
            out = self.run_example("root_pipeline.py", require_data("volumes", "ironProt.vtk"),
                                   "128", "101", "132", prefix)
            self.assertIn("simplification: Betti 19/2/0 -> 19/0/0", out)
            self.assertIn("skeleton:", out)
            self.assertTrue(os.path.exists(prefix + "-segmentation.vti"))
            self.assertTrue(os.path.exists(prefix + "-skeleton.vtp"))
            # A protein is no root system: the architecture part says so and stops.
            self.assertIn("is this a root system?", out)

    def test_root_pipeline_on_the_crown(self):
        with tempfile.TemporaryDirectory() as tmp:
            prefix = os.path.join(tmp, "crown")
            out = self.run_example("root_pipeline.py", require_data("ct-maize-root-crown"),
                                   "15", "11", "19", prefix)
            self.assertIn("broke 26 cycles", out)
            self.assertIn("nodal", out)
            for suffix in ("-hierarchy.vtp", ".rsml"):
                self.assertTrue(os.path.exists(prefix + suffix))


if __name__ == "__main__":
    run_tests()
