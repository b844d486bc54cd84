"""The architecture stage from Python and the CLI: cycle breaking, hierarchy,
traits, RSML and the original TopoRoot's PLY, on generated skeletons (always)
and on the real files of ../shared/data (skipped without them)."""
import csv
import json
import math
import os
import shutil
import subprocess
import tempfile
import unittest
import xml.etree.ElementTree as ElementTree

import numpy
from vtkmodules.vtkCommonCore import vtkFloatArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

import toporoot
from toporoot_testing import ErrorCatcher, cli, require_data, run_tests


def synthetic_skeleton(touch=False):
    """A stem (radius 8) along +z with two whorls of four nodal roots (radius
    1.2, 60 degrees off the stem, 100 long), each with two horizontal laterals
    (radius 0.4, 20 long) at 40 and 70; with `touch`, a link between two
    parallel nodal roots makes a cycle."""
    points, radius, lines = [], [], []

    def point(p, r):
        points.append(p)
        radius.append(r)
        return len(points) - 1

    def line(start, direction, length, r):
        ids = [start]
        p0 = numpy.array(points[start])
        for t in range(1, length + 1):
            ids.append(point(tuple(p0 + t * numpy.asarray(direction)), r))
        lines.append(ids)
        return ids

    stem = [point((0.0, 0.0, float(z)), 8.0) for z in range(81)]
    lines.append(stem)
    nodal = []
    for z0 in (30, 50):
        for k in range(4):
            a = k * math.pi / 2
            d = (math.sin(math.pi / 3) * math.cos(a), math.sin(math.pi / 3) * math.sin(a), 0.5)
            ids = line(stem[z0], d, 100, 1.2)
            nodal.append(ids)
            h = (-math.sin(a), math.cos(a), 0.0)
            for t, side in ((40, 1), (70, -1)):
                line(ids[t], (side * h[0], side * h[1], 0.0), 20, 0.4)
    if touch:
        a, b = nodal[0][80], nodal[4][80]  # same azimuth, 20 apart in z
        ids = [a]
        for k in range(1, 20):
            ids.append(point(tuple(numpy.array(points[a]) + (0, 0, k)), 1.2))
        ids.append(b)
        lines.append(ids)
    poly = vtkPolyData()
    pts = vtkPoints()
    for p in points:
        pts.InsertNextPoint(p)
    poly.SetPoints(pts)
    cells = vtkCellArray()
    for ids in lines:
        cells.InsertNextCell(len(ids))
        for i in ids:
            cells.InsertCellPoint(i)
    poly.SetLines(cells)
    r = vtkFloatArray()
    r.SetName("Radius")
    for value in radius:
        r.InsertNextValue(value)
    poly.GetPointData().AddArray(r)
    return poly


def hierarchy_of(poly, **settings):
    breaking = toporoot.vtkRootCycleBreaking()
    breaking.SetInputData(poly)
    hierarchy = toporoot.vtkRootHierarchy()
    hierarchy.SetInputConnection(breaking.GetOutputPort())
    for key, value in settings.items():
        getattr(hierarchy, "Set" + key)(value)
    errors = ErrorCatcher(hierarchy)
    errors_breaking = ErrorCatcher(breaking)
    hierarchy.Update()
    return breaking, hierarchy, errors.messages + errors_breaking.messages


def field(data, name):
    return data.GetFieldData().GetArray(name).GetValue(0)


def cell_array(poly, name):
    a = poly.GetCellData().GetArray(name)
    return [int(a.GetValue(i)) for i in range(a.GetNumberOfTuples())]


def root_lengths(poly):
    """Length of each non-region polyline, by RootId."""
    lengths = {}
    ids = cell_array(poly, "RootId")
    region = poly.GetCellData().GetArray("StemRegion")
    for c in range(poly.GetNumberOfCells()):
        if region is not None and region.GetValue(c):
            continue
        cell = poly.GetCell(c)
        pts = [numpy.array(poly.GetPoint(cell.GetPointId(i))) for i in range(cell.GetNumberOfPoints())]
        lengths[ids[c]] = sum(numpy.linalg.norm(b - a) for a, b in zip(pts, pts[1:]))
    return lengths


def run(*args):
    p = subprocess.run([cli(), *args], capture_output=True, text=True, timeout=900)
    return p.returncode, p.stdout, p.stderr


class HierarchyTest(unittest.TestCase):
    def test_levels_and_counts(self):
        _, h, errors = hierarchy_of(synthetic_skeleton())
        self.assertEqual(errors, [])
        out = h.GetOutput()
        per_level = out.GetFieldData().GetArray("RootsPerLevel")
        self.assertEqual([per_level.GetValue(i) for i in range(per_level.GetNumberOfTuples())], [1, 8, 16])
        levels = out.GetPointData().GetArray("Level")
        self.assertTrue(all(levels.GetValue(i) >= 0 for i in range(levels.GetNumberOfTuples())))
        growth = out.GetFieldData().GetArray("GrowthDirection")
        self.assertAlmostEqual(growth.GetComponent(0, 2), 1.0)
        self.assertEqual(out.GetPointData().GetArray("LevelColour").GetNumberOfComponents(), 3)

    def test_touching_is_detached_and_nodal_roots_stay(self):
        breaking, h, errors = hierarchy_of(synthetic_skeleton(touch=True))
        self.assertEqual(errors, [])
        tree = breaking.GetOutput()
        self.assertEqual(field(tree, "CyclesBefore"), 1)
        self.assertEqual(field(tree, "ArcsDetached"), 1)
        levels = cell_array(h.GetOutput(), "Level")
        self.assertEqual(levels.count(1), 8)

    def test_traits_tables(self):
        _, h, _ = hierarchy_of(synthetic_skeleton())
        traits = toporoot.vtkRootTraits()
        traits.SetInputConnection(h.GetOutputPort())
        traits.Update()
        levels = traits.GetOutputDataObject(0)
        rows = {levels.GetValueByName(r, "group").ToString(): r for r in range(levels.GetNumberOfRows())}
        self.assertEqual(levels.GetValueByName(rows["nodal"], "count").ToInt(), 8)
        self.assertEqual(levels.GetValueByName(rows["lateral 1"], "count").ToInt(), 16)
        # Measured from the parent's surface: perpendicular to a nodal root of radius 1.2.
        self.assertAlmostEqual(levels.GetValueByName(rows["lateral 1"], "total_length").ToDouble(), 16 * (20.0 - 1.2),
                               places=4)
        self.assertAlmostEqual(levels.GetValueByName(rows["nodal"], "average_emergence_angle").ToDouble(), 60, 5)
        self.assertAlmostEqual(levels.GetValueByName(rows["lateral 1"], "average_tip_angle").ToDouble(), 90, 5)
        roots = traits.GetOutputDataObject(1)
        names = [roots.GetColumnName(c) for c in range(roots.GetNumberOfColumns())]
        self.assertEqual(names, ["root_id", "parent_id", "level", "level_name", "length", "radius", "diameter", "tortuosity",
                                 "emergence_angle", "midpoint_angle", "tip_angle", "children",
                                 "base_x", "base_y", "base_z", "tip_x", "tip_y", "tip_z"])
        system = traits.GetOutputDataObject(2)
        self.assertEqual(system.GetValueByName(0, "root_count").ToInt(), 24)
        self.assertTrue(math.isnan(system.GetValueByName(0, "volume").ToDouble()))

    def test_bad_input(self):
        empty = vtkPolyData()
        empty.SetPoints(vtkPoints())
        _, _, errors = hierarchy_of(empty)
        self.assertTrue(any("empty" in e for e in errors), errors)
        poly = synthetic_skeleton()
        poly.GetPointData().GetArray("Radius").SetValue(7, float("nan"))
        _, h, errors = hierarchy_of(poly)
        self.assertTrue(any("NaN" in e for e in errors), errors)
        flat = synthetic_skeleton()
        r = flat.GetPointData().GetArray("Radius")
        for i in range(r.GetNumberOfTuples()):
            r.SetValue(i, 1.0)
        _, _, errors = hierarchy_of(flat)
        self.assertTrue(any("no stem" in e.lower() for e in errors), errors)
        no_radius = synthetic_skeleton()
        no_radius.GetPointData().RemoveArray("Radius")
        _, _, errors = hierarchy_of(no_radius)
        self.assertTrue(any("Radius" in e for e in errors), errors)


class RSMLTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="toporoot-rsml-")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def write(self, hierarchy, name):
        path = os.path.join(self.tmp, name)
        w = toporoot.vtkRSMLWriter()
        w.SetInputConnection(hierarchy.GetOutputPort())
        w.SetFileName(path)
        w.SetUnit("mm")
        w.Write()
        self.assertTrue(w.GetSucceeded())
        return path

    def test_round_trip(self):
        _, h, _ = hierarchy_of(synthetic_skeleton())
        path = self.write(h, "synthetic.rsml")
        reader = toporoot.vtkRSMLReader()
        reader.SetFileName(path)
        reader.Update()
        back = reader.GetOutput()
        original = root_lengths(h.GetOutput())
        read = root_lengths(back)
        self.assertEqual(len(read), len(original))
        # Ids are renumbered in document order; compare the sorted lengths, and levels.
        for a, b in zip(sorted(original.values()), sorted(read.values())):
            self.assertLess(abs(a - b), 1e-6 * max(a, 1.0))
        self.assertEqual(sorted(cell_array(back, "Level")),
                         sorted(level for level, region in zip(cell_array(h.GetOutput(), "Level"),
                                                               cell_array(h.GetOutput(), "StemRegion"))
                                if not region))
        self.assertEqual(back.GetFieldData().GetAbstractArray("Unit").GetValue(0), "mm")
        # Every root's parent is one level up, as written.
        levels = dict(zip(cell_array(back, "RootId"), cell_array(back, "Level")))
        for root, parent in zip(cell_array(back, "RootId"), cell_array(back, "ParentRootId")):
            if parent >= 0:
                self.assertEqual(levels[parent], levels[root] - 1)
        radius = back.GetPointData().GetArray("Radius")
        self.assertAlmostEqual(max(radius.GetValue(i) for i in range(radius.GetNumberOfTuples())), 8.0, 5)

    def test_written_file_validates(self):
        schema = require_data("rsml", "rsml.xsd")
        if shutil.which("xmllint") is None:
            self.fail("xmllint (libxml2-utils) is missing; scripts/setup.sh installs it")
        _, h, _ = hierarchy_of(synthetic_skeleton())
        path = self.write(h, "valid.rsml")
        p = subprocess.run(["xmllint", "--noout", "--schema", schema, path], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)

    def test_real_files_read_with_their_root_counts(self):
        for name in ("anagallis.rsml", "nacry.rsml", "arabidopsis-simple.rsml"):
            path = require_data("rsml", name)
            # Counted independently: every <root> element, whatever its namespace.
            tree = ElementTree.parse(path)
            expected = sum(1 for e in tree.iter() if e.tag.split("}")[-1] == "root")
            with_polyline = sum(1 for e in tree.iter() if e.tag.split("}")[-1] == "root"
                                and len([p for g in e if g.tag.split("}")[-1] == "geometry"
                                         for pl in g if pl.tag.split("}")[-1] == "polyline"
                                         for p in pl if p.tag.split("}")[-1] == "point"]) >= 2)
            reader = toporoot.vtkRSMLReader()
            reader.SetFileName(path)
            errors = ErrorCatcher(reader)
            reader.Update()
            self.assertEqual(errors.messages, [], name)
            out = reader.GetOutput()
            self.assertEqual(field(out, "Roots"), expected, name)
            self.assertEqual(out.GetNumberOfCells(), with_polyline, name)
            traits = toporoot.vtkRootTraits()
            traits.SetInputConnection(reader.GetOutputPort())
            errors = ErrorCatcher(traits)
            traits.Update()
            self.assertEqual(errors.messages, [], name)

    def test_not_xml(self):
        path = os.path.join(self.tmp, "broken.rsml")
        with open(path, "w") as f:
            f.write("<rsml><scene><plant><root>")  # truncated
        reader = toporoot.vtkRSMLReader()
        reader.SetFileName(path)
        errors = ErrorCatcher(reader)
        reader.Update()
        self.assertTrue(any("not XML" in e for e in errors.messages), errors.messages)


class OriginalTopoRootTest(unittest.TestCase):
    def read(self):
        path = require_data("toporoot-output", "591-4-topo-with-plane.ply")
        reader = toporoot.vtkTopoRootPLYReader()
        reader.SetFileName(path)
        reader.Update()
        return path, reader

    def test_reader_matches_the_file(self):
        path, reader = self.read()
        with open(path) as f:
            lines = f.read().split("\n")
        header = lines[:lines.index("end_header")]
        vertices = int([h for h in header if h.startswith("element vertex")][0].split()[2])
        edges = int([h for h in header if h.startswith("element edge")][0].split()[2])
        body = lines[len(header) + 1:]
        levels = {}
        for row in body[:vertices]:
            level = int(row.split()[1])
            levels[level] = levels.get(level, 0) + 1
        out = reader.GetOutput()
        self.assertEqual(out.GetNumberOfPoints(), vertices)
        self.assertEqual(out.GetNumberOfLines(), edges)
        original = out.GetPointData().GetArray("OriginalLevel")
        counted = {}
        for i in range(original.GetNumberOfTuples()):
            counted[original.GetValue(i)] = counted.get(original.GetValue(i), 0) + 1
        self.assertEqual(counted, levels)
        self.assertIsNotNone(out.GetPointData().GetArray("StemPath"))

    def test_our_hierarchy_agrees_with_the_original(self):
        # The thesis' labelling (the deepest child continues a root, the stem
        # through every point above the threshold), as the original tool has it.
        _, reader = self.read()
        breaking = toporoot.vtkRootCycleBreaking()
        breaking.SetInputData(reader.GetOutput())
        breaking.SetStemEnd(toporoot.vtkRootCycleBreaking.Threshold)
        h = toporoot.vtkRootHierarchy()
        h.SetInputConnection(breaking.GetOutputPort())
        h.SetContinuation(toporoot.vtkRootHierarchy.Reach)
        h.SetStemEnd(toporoot.vtkRootHierarchy.Threshold)
        catcher = ErrorCatcher(h)
        h.Update()
        self.assertEqual(catcher.messages, [])
        out = h.GetOutput()
        ours = out.GetPointData().GetArray("Level")
        theirs = reader.GetOutput().GetPointData().GetArray("OriginalLevel")
        # The original numbers the stem path 0, the stem region 1, nodal roots 2, ...
        agree = sum(ours.GetValue(i) == max(theirs.GetValue(i) - 1, 0) for i in range(theirs.GetNumberOfTuples()))
        share = agree / theirs.GetNumberOfTuples()
        print("per-vertex level agreement with the original TopoRoot: %.1f %%" % (100 * share))
        self.assertGreaterEqual(share, 0.90)  # measured 90.6 % (Benchmarks/architecture.py)

    def test_wrong_header(self):
        tmp = tempfile.mkdtemp()
        try:
            path = os.path.join(tmp, "bad.ply")
            with open(path, "w") as f:
                f.write("ply\nformat binary_little_endian 1.0\nend_header\n")
            reader = toporoot.vtkTopoRootPLYReader()
            reader.SetFileName(path)
            errors = ErrorCatcher(reader)
            reader.Update()
            self.assertTrue(any("binary" in e for e in errors.messages), errors.messages)
            with open(path, "w") as f:
                f.write("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                        "property float z\nelement edge 1\nproperty int vertex1\nproperty int vertex2\n"
                        "end_header\n0 0 0\n1 0 0\n")
            errors = ErrorCatcher(reader)
            reader.Modified()
            reader.Update()
            # Too short for what its header declares: refused before reading the body.
            self.assertTrue(any("more than its 12 bytes after the header can hold" in e for e in errors.messages),
                            errors.messages)
        finally:
            shutil.rmtree(tmp)


class HierarchyCliTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="toporoot-hier-")
        cls.skeleton = os.path.join(cls.tmp, "skel.vtp")
        w = vtkXMLPolyDataWriter()
        w.SetInputData(synthetic_skeleton(touch=True))
        w.SetFileName(cls.skeleton)
        w.SetDataModeToAscii()
        w.Write()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def test_outputs(self):
        out = os.path.join(self.tmp, "tree.vtp")
        traits = os.path.join(self.tmp, "traits.csv")
        roots = os.path.join(self.tmp, "roots.csv")
        rsml = os.path.join(self.tmp, "roots.rsml")
        code, stdout, err = run("hierarchy", self.skeleton, "--out", out, "--traits", traits, "--roots",
                                roots, "--rsml", rsml, "--format", "json")
        self.assertEqual(code, 0, err)
        rows = [json.loads(line) for line in stdout.strip().splitlines()]
        by_group = {r["group"]: r for r in rows}
        self.assertEqual(by_group["nodal"]["count"], 8)
        self.assertIn("broke 1 cycles", err)
        with open(roots) as f:
            table = list(csv.DictReader(f))
        self.assertEqual(sum(1 for r in table if r["level"] == "1"), 8)
        self.assertIn("emergence_angle_deg", table[0])
        with open(traits) as f:
            self.assertEqual(next(csv.reader(f))[0], "group")
        self.assertTrue(os.path.exists(rsml))
        self.assertEqual([f for f in os.listdir(self.tmp) if ".tmp-" in f], [])

    def test_bad_input_leaves_no_output(self):
        out = os.path.join(self.tmp, "none.vtp")
        bad = os.path.join(self.tmp, "bad.rsml")
        with open(bad, "w") as f:
            f.write("this is not XML")
        code, _, err = run("hierarchy", bad, "--out", out, "--roots", os.path.join(self.tmp, "none.csv"))
        self.assertEqual(code, 1, err)
        self.assertEqual(len(err.strip().splitlines()), 1, err)
        self.assertIn("not XML", err)
        self.assertFalse(os.path.exists(out))
        self.assertFalse(os.path.exists(os.path.join(self.tmp, "none.csv")))
        code, _, err = run("hierarchy", self.skeleton, "--out", out, "--stem-lower", "0.95")
        self.assertEqual(code, 2, err)
        code, _, err = run("hierarchy", os.path.join(self.tmp, "missing.vtp"), "--out", out)
        self.assertEqual(code, 1, err)
        self.assertIn("does not exist", err)

    def test_ct_crown_end_to_end(self):
        """The real crown: hollow fill + simplification at 11/15/19 + skeleton +
        hierarchy. A maize crown of 54-57 days (the thesis' material) has 5-6
        whorls of about 6-15 nodal roots: 30 to 100 nodal roots is plausible."""
        ct = require_data("ct-maize-root-crown")
        seg = os.path.join(self.tmp, "seg.vti")
        skel = os.path.join(self.tmp, "ct.vtp")
        tree = os.path.join(self.tmp, "ct-tree.vtp")
        code, _, err = run("simplify", ct, "--S", "15", "--N", "11", "--K", "19", "--fill-hollow",
                           "--out", seg, "--no-progress")
        self.assertEqual(code, 0, err)
        code, _, err = run("skeleton", seg, "--out", skel, "--no-progress")
        self.assertEqual(code, 0, err)
        code, stdout, err = run("hierarchy", skel, "--out", tree, "--segmentation", seg, "--format", "json",
                                "--system", os.path.join(self.tmp, "system.csv"))
        self.assertEqual(code, 0, err)
        rows = {r["group"]: r for r in map(json.loads, stdout.strip().splitlines())}
        print("CT crown:", rows["nodal"]["count"], "nodal roots")
        self.assertGreaterEqual(rows["nodal"]["count"], 30)
        self.assertLessEqual(rows["nodal"]["count"], 100)
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(tree)
        reader.Update()
        out = reader.GetOutput()
        level = out.GetPointData().GetArray("Level")
        used = set()
        for c in range(out.GetNumberOfCells()):
            cell = out.GetCell(c)
            used.update(cell.GetPointId(i) for i in range(cell.GetNumberOfPoints()))
        self.assertTrue(all(level.GetValue(i) >= 0 for i in used))
        # A tree: the points on roots and the edges between them.
        edges = set()
        for c in range(out.GetNumberOfCells()):
            cell = out.GetCell(c)
            ids = [cell.GetPointId(i) for i in range(cell.GetNumberOfPoints())]
            edges.update(tuple(sorted(e)) for e in zip(ids, ids[1:]))
        self.assertEqual(len(edges), len(used) - 1)
        with open(os.path.join(self.tmp, "system.csv")) as f:
            system = next(csv.DictReader(f))
        self.assertGreater(float(system["volume_px3"]), 0)
        self.assertGreater(float(system["surface_area_px2"]), 0)


if __name__ == "__main__":
    run_tests()
