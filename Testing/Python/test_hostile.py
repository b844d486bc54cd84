"""Hostile input through the command line: every malformed file is refused
with one readable sentence (exit 1, no 'std::' text), quickly and without
large allocations, and nothing is written in its place. Each case here was
crashed on, or silently misread, before (main c4d9807)."""
import os
import shutil
import subprocess
import tempfile
import time
import unittest

from toporoot_testing import cli, run_tests

PLY_HEADER = ("ply\nformat ascii 1.0\nelement vertex {n}\nproperty float x\nproperty float y\n"
              "property float z\nproperty float radius\nelement edge {e}\nproperty int vertex1\n"
              "property int vertex2\nend_header\n")


def rsml(roots):
    return ('<?xml version="1.0" encoding="UTF-8"?>\n<rsml><metadata><unit>cm</unit></metadata>'
            '<scene><plant>' + roots + '</plant></scene></rsml>\n')


def root(points, level=None, diameters=None, inner=""):
    props = '<properties><level value="%s"/></properties>' % level if level is not None else ""
    geometry = "<geometry><polyline>" + "".join(
        '<point x="%s" y="%s" z="%s"/>' % p for p in points) + "</polyline></geometry>"
    functions = ""
    if diameters is not None:
        functions = ('<functions><function name="diameter" domain="polyline">' +
                     "".join('<sample value="%s"/>' % d for d in diameters) + "</function></functions>")
    return "<root>" + props + geometry + functions + inner + "</root>"


STRAIGHT = [(0, 0, 0), (0, 0, 1), (0, 0, 2)]


class HostileInputTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="toporoot-hostile-")

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def write(self, name, text):
        path = os.path.join(self.tmp, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def refused(self, args, fragment, seconds=30):
        out = os.path.join(self.tmp, "out.vtp")
        start = time.monotonic()
        p = subprocess.run([cli(), *args, "--out", out], capture_output=True, text=True, timeout=seconds)
        self.assertLess(time.monotonic() - start, seconds)
        self.assertEqual(p.returncode, 1, p.stderr)
        lines = p.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, p.stderr)
        self.assertIn(fragment, lines[0])
        self.assertNotIn("std::", p.stderr)
        self.assertFalse(os.path.exists(out), "a result was written for a refused input")
        return lines[0]

    def test_rsml_read_when_well_formed(self):
        path = self.write("good.rsml", rsml(root(STRAIGHT, level=1, diameters=[0.2, 0.2, 0.1],
                                                 inner=root([(0, 0, 1), (1, 0, 1)], level=2))))
        p = subprocess.run([cli(), "hierarchy", path, "--out", os.path.join(self.tmp, "h.vtp")],
                           capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)

    def test_rsml_non_numeric_coordinate(self):
        # Read as 0 (atof) before.
        self.refused(["hierarchy", self.write("abc.rsml", rsml(root([(0, 0, 0), ("abc", 0, 1)])))],
                     'x="abc", which is not a finite number')
        self.refused(["hierarchy", self.write("nan.rsml", rsml(root([(0, 0, 0), (0, "nan", 1)])))],
                     "not a finite number")

    def test_rsml_huge_level(self):
        # A row per level up to it: about 48 GB before.
        self.refused(["hierarchy", self.write("level.rsml", rsml(root(STRAIGHT, level=2147483647)))],
                     "a level is a whole number from 0 to 1000")
        self.refused(["hierarchy", self.write("level2.rsml", rsml(root(STRAIGHT, level="2.5")))],
                     "a level is a whole number")

    def test_rsml_diameters_per_point(self):
        # Radius 0 everywhere before, silently.
        self.refused(["hierarchy", self.write("d.rsml", rsml(root(STRAIGHT, diameters=[0.2, 0.1])))],
                     "2 diameter samples for 3 points")
        self.refused(["hierarchy", self.write("dn.rsml", rsml(root(STRAIGHT, diameters=[0.2, "x", 0.1])))],
                     "not a number of at least 0")

    def test_rsml_nested_deep(self):
        # 20 000 nested roots overflowed the stack.
        depth = 20000
        text = rsml("<root>" * depth + "</root>" * depth)
        self.refused(["hierarchy", self.write("deep.rsml", text)], "more than 1000 deep")

    def test_ply_self_loops(self):
        # A segmentation fault in cycle breaking before.
        path = self.write("loops.ply", PLY_HEADER.format(n=3, e=2) + "0 0 0 1\n0 0 1 1\n0 0 2 1\n1 1\n1 1\n")
        self.refused(["hierarchy", path], "no extent")

    def test_ply_huge_declared_count(self):
        # std::bad_alloc before: the declared count was allocated first.
        path = self.write("huge.ply", PLY_HEADER.format(n=4000000000, e=1) + "0 0 0 1\n")
        self.refused(["hierarchy", path], "more than TopoRoot indexes")
        path = self.write("big.ply", PLY_HEADER.format(n=100000000, e=1) + "0 0 0 1\n")
        self.refused(["hierarchy", path], "bytes after the header can hold")


if __name__ == "__main__":
    run_tests()
