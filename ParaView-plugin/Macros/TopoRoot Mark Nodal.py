# TopoRoot macro: marks the selected roots nodal, as an edit of a TopoRoot Hierarchy Edits
# filter (made on the selected hierarchy when there is none); Edit > Undo
# takes it back. Macros > Import new macro... adds it to the toolbar.
from toporoot import edits

edits.apply_to_selection("mark_nodal")
