"""Units: RSML at the right scale, the voxel size and its unit.

RSML stores geometry and diameters in pixels; <unit> names the physical unit
and <resolution> is pixels per unit (SmartRoot writes inch and 300 for a
300 dpi scan). The RSML here is written and read back with ElementTree,
from the specification, not with our own code.
"""
import csv
import math
import os
import shutil
import subprocess
import tempfile
import unittest
from xml.etree import ElementTree

from toporoot_testing import cli, require_data, run_tests


def run(*args):
    p = subprocess.run([cli(), *args], capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def rsml_roots(path):
    """(unit, resolution, [(level, [points in pixels], [diameters in pixels])]) by ElementTree."""
    tree = ElementTree.parse(path)
    local = lambda e: e.tag.split("}")[-1]
    meta = next(e for e in tree.iter() if local(e) == "metadata")
    unit = next(e.text for e in meta if local(e) == "unit")
    resolution = float(next(e.text for e in meta if local(e) == "resolution"))
    roots = []
    for r in tree.iter():
        if local(r) != "root":
            continue
        points = [(float(p.get("x")), float(p.get("y")), float(p.get("z", 0)))
                  for g in r if local(g) == "geometry" for pl in g for p in pl if local(p) == "point"]
        diameters = [float(s.get("value") if s.get("value") is not None else s.text)
                     for f in r if local(f) == "functions" for fn in f if fn.get("name") == "diameter"
                     for s in fn]
        level = [int(l.text) for pr in r if local(pr) == "properties" for l in pr if local(l) == "level"]
        roots.append((level[0] if level else None, points, diameters))
    return unit, resolution, roots


def polyline_length(points):
    return sum(math.dist(a, b) for a, b in zip(points, points[1:]))


class UnitsTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="toporoot-units-")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def write_other_tools_rsml(self, name, resolution):
        """A 3D RSML as another tool writes it: a vertical primary root of 250 pixels with a
        horizontal lateral of 100, diameters 10 and 4 pixels, in cm at `resolution` pixels per cm."""
        rsml = ElementTree.Element("rsml")
        meta = ElementTree.SubElement(rsml, "metadata")
        for tag, text in (("version", "1"), ("unit", "cm"), ("resolution", str(resolution)),
                          ("software", "another tool")):
            ElementTree.SubElement(meta, tag).text = text
        plant = ElementTree.SubElement(ElementTree.SubElement(rsml, "scene"), "plant")

        def root(parent, points, diameter):
            r = ElementTree.SubElement(parent, "root")
            line = ElementTree.SubElement(ElementTree.SubElement(r, "geometry"), "polyline")
            for x, y, z in points:
                ElementTree.SubElement(line, "point", x=str(x), y=str(y), z=str(z))
            fn = ElementTree.SubElement(ElementTree.SubElement(r, "functions"), "function",
                                        name="diameter", domain="polyline")
            for _ in points:
                ElementTree.SubElement(fn, "sample", value=str(diameter))
            return r
        primary = root(plant, [(500, 500, 1000 - 25 * k) for k in range(11)], 10)
        root(primary, [(500 + 10 * k, 500, 900) for k in range(11)], 4)
        path = os.path.join(self.tmp, name)
        ElementTree.ElementTree(rsml).write(path, xml_declaration=True, encoding="UTF-8")
        return path

    def phantom(self, max_level=2):
        """A small phantom crown in cm (0.1 cm voxels); its folder."""
        phantom = os.path.join(self.tmp, "p")
        code, _, err = run("phantom", "--out", phantom, "--nodal", "4", "--whorls", "1", "--max-level",
                           str(max_level), "--nodal-length", "3,4", "--voxel-size", "0.1", "--no-progress")
        self.assertEqual(code, 0, err)
        return phantom

    def analyze(self, phantom, name, *extra):
        """`analyze` of the phantom's image at the protocol's thresholds for h = 0.1; its folder."""
        out = os.path.join(self.tmp, name)
        code, _, err = run("analyze", os.path.join(phantom, "image.vti"), "--out", out, "--S", "-0.025",
                           "--N", "-0.1", "--K", "0", "--min-aspect", "4", "--no-progress", *extra)
        self.assertEqual(code, 0, err)
        return out

    def test_rsml_of_another_tool_reads_at_its_scale(self):
        # 25 pixels per cm: the primary root is 10 cm long, the lateral 4 cm.
        path = self.write_other_tools_rsml("other.rsml", 25)
        out = os.path.join(self.tmp, "h")
        os.makedirs(out)
        code, _, err = run("hierarchy", path, "--out", os.path.join(out, "tree.vtp"),
                           "--roots", os.path.join(out, "roots.csv"), "--no-progress")
        self.assertEqual(code, 0, err)
        with open(os.path.join(out, "roots.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
        lengths = sorted(float(r["length_cm"]) for r in rows)
        self.assertEqual(len(lengths), 2)
        # The lateral is measured from its parent's surface: 4 cm less the primary's radius.
        self.assertAlmostEqual(lengths[0], 4.0 - 0.2, places=4)
        self.assertAlmostEqual(lengths[1], 10.0, places=4)
        # Diameters of 10 and 4 pixels at 25 per cm.
        self.assertEqual(sorted(round(float(r["radius_cm"]), 4) for r in rows), [0.08, 0.2])
        self.assertEqual(sorted(round(float(r["diameter_cm"]), 4) for r in rows), [0.16, 0.4])

    def test_resolution_must_be_a_number_above_zero(self):
        for bad in ("0", "-3", "abc"):
            path = self.write_other_tools_rsml("bad%s.rsml" % bad, bad)
            code, _, err = run("hierarchy", path, "--out", os.path.join(self.tmp, "x.vtp"), "--no-progress")
            self.assertEqual(code, 1, err)
            self.assertIn("pixels per unit", err)

    def test_analysis_writes_rsml_in_the_images_unit(self):
        # A phantom in cm: its image carries the unit, and the analysis' RSML
        # says cm at 1 pixel per cm, with lengths matching roots.csv.
        phantom = self.phantom()
        out = self.analyze(phantom, "a")
        unit, resolution, roots = rsml_roots(os.path.join(out, "roots.rsml"))
        self.assertEqual(unit, "cm")
        self.assertEqual(resolution, 1.0)
        # Every RSML point, in cm, is a point of the hierarchy (world units, cm).
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(os.path.join(out, "hierarchy.vtp"))
        reader.Update()
        pts = reader.GetOutput().GetPoints()
        known = {tuple(round(c, 4) for c in pts.GetPoint(i)) for i in range(pts.GetNumberOfPoints())}
        written = [tuple(round(c / resolution, 4) for c in p) for _, points, _ in roots for p in points]
        self.assertGreater(len(written), 20)
        self.assertEqual([p for p in written if p not in known], [])
        # The truth's RSML is in cm too.
        self.assertEqual(rsml_roots(os.path.join(phantom, "truth", "roots.rsml"))[0], "cm")

    def test_rsml_keeps_the_growth_direction(self):
        # Read back, our RSML gave other angles (a stem's emergence 20.8 -> 44.2
        # degrees): the direction they are measured against was not saved.
        out = self.analyze(self.phantom(), "a", "--growth", "0.3,0.1,-1")
        tree = ElementTree.parse(os.path.join(out, "roots.rsml"))
        g = next(e for e in tree.iter() if e.tag == "growth-direction")
        direction = [float(g.get(a)) for a in "xyz"]
        norm = math.sqrt(0.3 ** 2 + 0.1 ** 2 + 1)
        for got, want in zip(direction, (0.3 / norm, 0.1 / norm, -1 / norm)):
            self.assertAlmostEqual(got, want, places=5)
        back = os.path.join(self.tmp, "back")
        os.makedirs(back)
        code, _, err = run("hierarchy", os.path.join(out, "roots.rsml"), "--out", os.path.join(back, "t.vtp"),
                           "--roots", os.path.join(back, "roots.csv"), "--no-progress")
        self.assertEqual(code, 0, err)
        stems, nodal = [], []
        for folder in (out, back):
            with open(os.path.join(folder, "roots.csv"), newline="") as f:
                rows = list(csv.DictReader(f))
            stems.append(next(r for r in rows if r["level"] == "0"))
            nodal.append(sorted((float(r["emergence_angle_deg"]), float(r["tip_angle_deg"])) for r in rows
                                if r["level"] == "1"))
        self.assertAlmostEqual(float(stems[0]["length_cm"]), float(stems[1]["length_cm"]), places=4)
        # A stem has no parent, and no angles: empty cells, in both.
        self.assertEqual([s["emergence_angle_deg"] for s in stems], ["", ""])
        # The nodal roots' angles, measured against the saved direction, come
        # back within 4 degrees (measured 1.5 to 4: RSML has no stem region, so
        # a nodal root's base moves to its first point). Against the stem's axis
        # instead, 17 degrees from the direction given, they would not.
        self.assertEqual(len(nodal[0]), len(nodal[1]))
        self.assertGreater(len(nodal[0]), 0)
        for (e0, t0), (e1, t1) in zip(nodal[0], nodal[1]):
            self.assertAlmostEqual(e0, e1, delta=5)
            self.assertAlmostEqual(t0, t1, delta=5)

    def test_voxel_size_and_unit_of_slices(self):
        crown = require_data("ct-maize-root-crown")
        # A unit for slices that carry no voxel size would call voxels centimetres.
        code, _, err = run("analyze", crown, "--out", os.path.join(self.tmp, "u"), "--unit", "cm", "--no-progress")
        self.assertEqual(code, 2, err)
        self.assertIn("give --voxel-size too", err)
        code, _, err = run("analyze", crown, "--out", os.path.join(self.tmp, "v"), "--voxel-size", "0.04",
                           "--no-progress")
        self.assertEqual(code, 2, err)
        self.assertIn("--voxel-size needs --unit", err)
        code, _, err = run("analyze", crown, "--out", os.path.join(self.tmp, "w"), "--voxel-size", "0,1,1",
                           "--unit", "cm", "--no-progress")
        self.assertEqual(code, 2, err)

    def test_voxel_size_scales_the_results(self):
        # The same phantom image read at twice its voxel size: twice the lengths, in the unit given.
        phantom = self.phantom(max_level=1)
        lengths = {}
        for name, extra in (("a", []), ("b", ["--voxel-size", "0.2", "--unit", "mm"])):
            out = self.analyze(phantom, name, *extra)
            with open(os.path.join(out, "system.csv"), newline="") as f:
                lengths[name] = float(next(csv.DictReader(f))["total_length_" + ("cm" if name == "a" else "mm")])
            unit = rsml_roots(os.path.join(out, "roots.rsml"))[0]
            self.assertEqual(unit, "cm" if name == "a" else "mm")
        self.assertAlmostEqual(lengths["b"] / lengths["a"], 2.0, delta=0.02)

    def test_nacry_reads_in_inches(self):
        # SmartRoot's file: inch, 300 pixels per inch; its pixel coordinates reach about 5100.
        path = require_data("rsml", "nacry.rsml")
        _, resolution, roots = rsml_roots(path)
        self.assertEqual(resolution, 300.0)
        widest = max(x for _, points, _ in roots for x, _, _ in points)
        import toporoot
        reader = toporoot.vtkRSMLReader()
        reader.SetFileName(path)
        reader.Update()
        bounds = reader.GetOutput().GetBounds()
        self.assertAlmostEqual(bounds[1], widest / 300.0, places=4)

    def test_unit_travels_from_the_image_to_every_table(self):
        # The analysis' skeleton and hierarchy files say their unit: `hierarchy`
        # on them names its columns in it, as `analyze` does.
        out = self.analyze(self.phantom(max_level=1), "a")
        header = next(csv.reader(open(os.path.join(out, "system.csv"))))
        self.assertIn("total_length_cm", header)
        for name in ("skeleton.vtp", "hierarchy.vtp"):
            system = os.path.join(self.tmp, name + ".csv")
            code, _, err = run("hierarchy", os.path.join(out, name), "--out", os.path.join(self.tmp, "t.vtp"),
                               "--system", system, "--no-progress")
            self.assertEqual(code, 0, err)
            with open(system, newline="") as f:
                self.assertIn("total_length_cm", next(csv.reader(f)), name)
        # A skeleton that says nothing of its unit: "unknown", and a warning, not pixels.
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(os.path.join(out, "skeleton.vtp"))
        reader.Update()
        bare = reader.GetOutput()
        bare.GetFieldData().RemoveArray("SpatialUnit")
        writer = vtkXMLPolyDataWriter()
        writer.SetInputData(bare)
        writer.SetFileName(os.path.join(self.tmp, "bare.vtp"))
        writer.Write()
        system = os.path.join(self.tmp, "bare.csv")
        code, _, err = run("hierarchy", os.path.join(self.tmp, "bare.vtp"), "--out", os.path.join(self.tmp, "b.vtp"),
                           "--system", system, "--no-progress")
        self.assertEqual(code, 0, err)
        self.assertIn("does not say the unit of its coordinates", err)
        with open(system, newline="") as f:
            self.assertIn("total_length_unknown", next(csv.reader(f)))

    def test_batch_of_mixed_units_fails_the_odd_sample_only(self):
        # Two samples in cm and one in mm: one table holds one unit, so the mm
        # sample is failed with the reason, the others are in it, and a second
        # run resumes the same way (the batch went down on the first).
        samples = os.path.join(self.tmp, "mixed")
        os.makedirs(samples)
        for name, unit in (("a", "cm"), ("b", "mm"), ("c", "cm")):
            folder = os.path.join(self.tmp, "phantom-" + name)
            code, _, err = run("phantom", "--out", folder, "--nodal", "4", "--whorls", "1", "--max-level", "1",
                               "--nodal-length", "3,4", "--voxel-size", "0.1", "--unit", unit, "--no-progress")
            self.assertEqual(code, 0, err)
            shutil.copy(os.path.join(folder, "image.vti"), os.path.join(samples, name + ".vti"))
        out = os.path.join(self.tmp, "mixed-batch")
        for attempt in (1, 2):
            code, _, err = run("batch", samples, "--out", out, "--S", "-0.025", "--N", "-0.1", "--K", "0",
                               "--no-progress")
            self.assertEqual(code, 1, err)
            with open(os.path.join(out, "status.csv"), newline="") as f:
                status = {row["sample"]: row for row in csv.DictReader(f)}
            self.assertEqual(status["b"]["status"], "failed", (attempt, status))
            self.assertIn("another unit", status["b"]["reason"])
            self.assertEqual({status[s]["status"] for s in "ac"} <= {"done", "skipped"}, True, (attempt, status))
            with open(os.path.join(out, "traits.csv"), newline="") as f:
                rows = list(csv.DictReader(f))
            self.assertEqual([r["sample"] for r in rows], ["a", "c"])
            self.assertIn("total_length_cm", rows[0])

    def write_nrrd(self, name, geometry):
        path = os.path.join(self.tmp, name)
        with open(path, "wb") as f:
            f.write(("NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 4 4\n" + geometry + "encoding: raw\n\n").encode()
                    + bytes(range(64)))
        return path

    def test_nrrd_space_units(self):
        # The header's unit names the spacing's unit (space units with space
        # directions, or the axes' units with spacings); none means ITK's mm.
        import toporoot
        space = "space dimension: 3\nspace directions: (0.5,0,0) (0,0.5,0) (0,0,0.5)\n"
        spacings = "spacings: 0.5 0.5 0.5\n"
        for geometry, want in ((space + 'space units: "cm" "cm" "cm"\n', "cm"),
                               (spacings + 'units: "microns" "microns" "microns"\n', "um"),
                               (spacings + 'units: "" "" ""\n', "mm"), (spacings, "mm"), (space, "mm")):
            reader = toporoot.vtkImageStackReader()
            reader.SetFileName(self.write_nrrd("u.nrrd", geometry))
            reader.Update()
            self.assertEqual(reader.GetSpatialUnit(), want, geometry)
            self.assertEqual(reader.GetOutput().GetSpacing(), (0.5, 0.5, 0.5), geometry)
        # One unit for all axes: a header mixing them is refused, with both named.
        code, _, err = run("betti", self.write_nrrd("mixed.nrrd", space + 'space units: "mm" "cm" "mm"\n'),
                           "--threshold", "1")
        self.assertEqual(code, 1, err)
        self.assertIn("different units (mm and cm)", err)
        self.assertEqual(len(err.strip().splitlines()), 1, err)

if __name__ == "__main__":
    run_tests()
