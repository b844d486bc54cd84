"""Corrections by hand in ParaView: what the TopoRoot edit macros do.

Select roots (cells) of a hierarchy in the render view or the spreadsheet, or
the branch point where a root leaves its parent, then run a macro:

- "TopoRoot Mark Nodal" / "TopoRoot Mark Lateral" / "TopoRoot Delete Root":
  each selected root;
- "TopoRoot Attach Root": two roots selected, the one of higher level (else
  the shorter) is attached to the other;
- "TopoRoot Join Roots": two pieces selected become one root;
- "TopoRoot Save Edits": writes the edits beside the sample
  (<name>.edits.json), where `toporoot analyze --edits` and `batch` find them.

Each edit is appended to the Edits of a "TopoRoot Hierarchy Edits" filter (made
on the selected hierarchy when there is none) in one undo step, so Edit > Undo
takes it back. Edits name roots by their tips (docs/formats.md, "Edits").

The same functions work in pvpython, where the selection is set with
paraview.selection or an IDSelectionSource.
"""
import json
import os

ACTIONS = ("mark_nodal", "mark_lateral", "attach", "delete", "join")
_OTHER_KEY = {"attach": "to", "join": "with"}


def new_document(fingerprint="", sample="", unit="", tolerance=0.0):
    """An empty edits file (a dict; json.dumps writes it)."""
    return {"format": "toporoot-edits", "version": 1, "sample": sample, "fingerprint": fingerprint,
            "unit": unit, "tolerance": tolerance, "edits": []}


def parse(text):
    """The edits file `text` as a dict; ValueError for anything else."""
    doc = json.loads(text)
    if not isinstance(doc, dict) or doc.get("format") != "toporoot-edits" or doc.get("version") != 1:
        raise ValueError("not a TopoRoot edits file (format 'toporoot-edits', version 1)")
    doc.setdefault("edits", [])
    return doc


def edit(action, tip, other=None):
    """One edit: `tip` names the root (its tip's x, y, z); `other` the new
    parent's tip (attach) or the other piece's (join)."""
    if action not in ACTIONS:
        raise ValueError("%r is not an edit; the edits are %s" % (action, ", ".join(ACTIONS)))
    e = {"action": action, "tip": [float(v) for v in tip]}
    if action in _OTHER_KEY:
        if other is None:
            raise ValueError("%s needs a second root" % action)
        e[_OTHER_KEY[action]] = [float(v) for v in other]
    return e


def _servermanager():
    from paraview import servermanager
    return servermanager


def _text_field(data, name):
    a = data.GetFieldData().GetAbstractArray(name)
    return a.GetValue(0) if a is not None and a.GetNumberOfValues() > 0 else ""


def _roots_of(tree):
    """Root id -> (point ids, level) of a fetched hierarchy's polylines (stem region left out)."""
    cd = tree.GetCellData()
    ids, levels, region = cd.GetArray("RootId"), cd.GetArray("Level"), cd.GetArray("StemRegion")
    roots = {}
    for c in range(tree.GetNumberOfCells()):
        if region is not None and region.GetValue(c):
            continue
        cell = tree.GetCell(c)
        roots[int(ids.GetValue(c))] = ([cell.GetPointId(i) for i in range(cell.GetNumberOfPoints())],
                                       int(levels.GetValue(c)))
    return roots


def _length(tree, points):
    import math
    return sum(math.dist(tree.GetPoint(a), tree.GetPoint(b)) for a, b in zip(points, points[1:]))


def selected_roots(source, port=0):
    """The roots selected on `source` (output `port`), as dicts with id,
    level, tip, base and length, in the order of their ids. Selected cells
    name their roots; a selected point names the roots that start there (a
    branch point), else the root it lies on."""
    sm = _servermanager()
    selection = source.SMProxy.GetSelectionInput(port)
    if selection is None:
        return []
    from paraview.simple import OutputPort
    # Not registered: the pipeline browser and the active source stay as they are.
    extract = sm.filters.ExtractSelection(Input=OutputPort(source, port), Selection=sm._getPyProxy(selection))
    extract.UpdatePipeline()
    picked = sm.Fetch(extract)
    tree = sm.Fetch(source, idx=port)
    roots = _roots_of(tree)
    chosen = set()
    cell_ids = picked.GetCellData().GetArray("vtkOriginalCellIds")
    root_ids = picked.GetCellData().GetArray("RootId")
    region = picked.GetCellData().GetArray("StemRegion")
    point_ids = picked.GetPointData().GetArray("vtkOriginalPointIds")
    # Cells of the hierarchy come out with their RootId; selected points come
    # out as vertices of their own, without it.
    if root_ids is not None and cell_ids is not None:
        for i in range(picked.GetNumberOfCells()):
            if region is None or not region.GetValue(i):
                chosen.add(int(root_ids.GetValue(i)))
    elif point_ids is not None:
        point_root = tree.GetPointData().GetArray("RootId")
        for i in range(point_ids.GetNumberOfTuples()):
            q = int(point_ids.GetValue(i))
            starting = [r for r, (points, _) in roots.items() if points[0] == q]
            if starting:
                chosen.update(starting)
            elif point_root is not None and int(point_root.GetValue(q)) in roots:
                chosen.add(int(point_root.GetValue(q)))
    out = []
    for r in sorted(chosen):
        points, level = roots[r]
        out.append({"id": r, "level": level, "tip": tree.GetPoint(points[-1]),
                    "base": tree.GetPoint(points[0]), "length": _length(tree, points)})
    return out


def _upstream(source):
    """`source` and the proxies above it, nearest first (first inputs only)."""
    seen = 0
    while source is not None and seen < 100:
        yield source
        inputs = source.SMProxy.GetProperty("Input") if source.SMProxy.GetProperty("Input") else None
        if inputs is None or not inputs.GetNumberOfProxies():
            return
        source = _servermanager()._getPyProxy(inputs.GetProxy(0))
        seen += 1


def find_edits_filter(source):
    """The TopoRoot Hierarchy Edits filter at or above `source` (its
    Whorls or Traits downstream, say), or None."""
    for proxy in _upstream(source):
        if proxy.GetXMLName() == "TopoRootHierarchyEdits":
            return proxy
    return None


def edits_filter_for(source, port=0):
    """The TopoRoot Hierarchy Edits filter to add edits to: the one at or
    above `source`, else one fed by `source`'s output `port` (made when
    missing). Roots are named by their tips, which the filters below the
    edits (Root Whorls) keep, so a selection there names the same roots."""
    from paraview import simple
    found = find_edits_filter(source)
    if found is not None:
        return found
    for proxy in simple.GetSources().values():
        if proxy.GetXMLName() == "TopoRootHierarchyEdits":
            feeding = proxy.SMProxy.GetProperty("Input")
            if feeding.GetNumberOfProxies() and feeding.GetProxy(0).GetGlobalID() == source.SMProxy.GetGlobalID() and \
                    feeding.GetOutputPortForConnection(0) == port:
                return proxy
    if not hasattr(simple, "TopoRootHierarchyEdits"):
        # The plugin was loaded into another namespace (LoadPlugin(..., ns=globals())).
        simple._add_functions(vars(simple))
    made = simple.TopoRootHierarchyEdits(Input=simple.OutputPort(source, port))
    tree = _servermanager().Fetch(source, idx=port)
    doc = new_document(fingerprint=_text_field(tree, "SampleFingerprint"), sample=_sample_name(source),
                       unit=_text_field(tree, "SpatialUnit"))
    made.Edits = json.dumps(doc, indent=2)
    return made


def document_of(edits_filter):
    """The edits filter's edits as a dict (an empty file for none)."""
    text = edits_filter.Edits
    return parse(text) if text and text.strip() else new_document()


def _undoable(label, change):
    """Runs `change` as one step of ParaView's undo stack (when it has one)."""
    builder = _servermanager().vtkSMProxyManager.GetProxyManager().GetUndoStackBuilder()
    if builder is not None:
        builder.Begin(label)
    try:
        change()
    finally:
        if builder is not None:
            builder.EndAndPushToStack()


def add_edits(edits_filter, new_edits, label="TopoRoot edit"):
    """Appends `new_edits` (from edit()) to the filter's Edits, as one undo step."""
    doc = document_of(edits_filter)
    doc["edits"].extend(new_edits)
    text = json.dumps(doc, indent=2)

    def change():
        edits_filter.Edits = text
    _undoable(label, change)
    edits_filter.UpdatePipeline()
    return doc


def selected_port(source):
    """The output port of `source` that has a selection (the Hierarchy output
    of Root Analysis is its port 2), else 0."""
    for port in range(source.SMProxy.GetNumberOfOutputPorts()):
        if source.SMProxy.GetSelectionInput(port) is not None:
            return port
    return 0


def apply_to_selection(action, source=None, port=None):
    """The macros' body: `action` on the roots selected on `source` (the
    active source by default), on its output `port` (by default the one
    with a selection). Returns the edits filter."""
    from paraview import simple
    source = source or simple.GetActiveSource()
    if source is None:
        raise RuntimeError("select roots of a TopoRoot hierarchy first")
    if port is None:
        port = selected_port(source)
    roots = selected_roots(source, port)
    if not roots:
        raise RuntimeError("no root is selected on the active source: select roots (cells) or branch points "
                           "of a TopoRoot hierarchy first")
    if action in _OTHER_KEY:
        if len(roots) != 2:
            raise RuntimeError("%s takes two roots; %d are selected" % (action, len(roots)))
        if action == "attach":
            # The one moved: the higher level, else the shorter.
            moved, parent = sorted(roots, key=lambda r: (-r["level"], r["length"]))
            new = [edit("attach", moved["tip"], parent["tip"])]
        else:
            new = [edit("join", roots[0]["tip"], roots[1]["tip"])]
    else:
        new = [edit(action, r["tip"]) for r in roots]
    target = edits_filter_for(source, port)
    add_edits(target, new, "TopoRoot: " + action.replace("_", " "))
    report = _servermanager().Fetch(target, idx=1)
    for i in range(report.GetNumberOfRows()):
        if not report.GetValueByName(i, "applied").ToInt():
            print("TopoRoot: edit %d does not apply: %s" % (i + 1, report.GetValueByName(i, "message").ToString()))
    return target


def _reader_file(source):
    """The file name of the reader at the top of `source`'s pipeline, or ""."""
    seen = 0
    while source is not None and seen < 100:
        for key in ("FileName", "FileNames"):
            if key in source.ListProperties():
                value = source.GetPropertyValue(key)
                if isinstance(value, (list, tuple)):
                    value = value[0] if value else ""
                if value:
                    return str(value)
        source = getattr(source, "Input", None)
        if isinstance(source, (list, tuple)):
            source = source[0] if source else None
        source = getattr(source, "Proxy", source)  # an OutputPort
        seen += 1
    return ""


def _sample_name(source):
    name = os.path.basename(_reader_file(source).rstrip("/"))
    for ext in (".nii.gz", ".mha", ".mhd", ".nrrd", ".nhdr", ".nii", ".vti", ".tiff", ".tif"):
        if name.endswith(ext) and len(name) > len(ext):
            return name[:-len(ext)]
    return name


def edits_path_for(source):
    """Where a sample's edits are kept: <name>.edits.json beside the image the
    pipeline read ("" when it read none)."""
    path = _reader_file(source).rstrip("/")
    return os.path.join(os.path.dirname(path), _sample_name(source) + ".edits.json") if path else ""


def save(source, path=None):
    """Writes the edits of the TopoRoot Hierarchy Edits filter at or above
    `source` to `path` (default: beside the sample) and returns the path.
    Never makes a filter: with none, there is nothing to save."""
    edits_filter = find_edits_filter(source)
    if edits_filter is None:
        raise RuntimeError("no TopoRoot Hierarchy Edits filter at or above the active source: nothing to save "
                           "(make the active source the edits filter, or one below it)")
    path = path or edits_path_for(edits_filter)
    if not path:
        raise RuntimeError("this pipeline read no file: give the path to save the edits to")
    with open(path, "w") as f:
        f.write(json.dumps(document_of(edits_filter), indent=2) + "\n")
    return path


def load(edits_filter, path):
    """Sets the filter's edits to those of the file `path` (one undo step)."""
    with open(path) as f:
        doc = parse(f.read())
    text = json.dumps(doc, indent=2)

    def change():
        edits_filter.Edits = text
    _undoable("TopoRoot: load edits", change)
    return doc
