# TopoRoot macro: saves the edits of the TopoRoot Hierarchy Edits filter at
# or above the active source beside the sample (<name>.edits.json), where `toporoot analyze
# --edits` and `toporoot batch` find them. Macros > Import new macro...
from paraview.simple import GetActiveSource
from toporoot import edits

print("TopoRoot: edits saved to", edits.save(GetActiveSource()))
