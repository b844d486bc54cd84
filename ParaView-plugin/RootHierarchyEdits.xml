<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TopoRootHierarchyEdits" class="vtkRootHierarchyEdits" label="TopoRoot Hierarchy Edits">
      <Documentation short_help="Corrections by hand to a root hierarchy: mark nodal or lateral, attach, delete, join.">
        Applies a list of edits to a hierarchy: mark a root nodal or lateral, attach it to
        another root, delete a spurious root (with its laterals), or join two pieces into one
        root. Edits name roots by their tips, so the same list applies again to a re-analysis
        of the same sample (toporoot analyze --edits, and batch with name.edits.json beside
        the sample). Select roots in the render view or the spreadsheet and run a TopoRoot
        macro (Macros menu, from ParaView-plugin/Macros) to add an edit; Edit > Undo takes it
        back. Put TopoRoot Root Whorls and TopoRoot Root Traits after this filter: they
        follow every edit. An edit whose root is gone is reported (the Edits Report output),
        never dropped in silence.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A hierarchy: TopoRoot Root Analysis (its Hierarchy output), TopoRoot Root Hierarchy or the RSML reader.</Documentation>
      </InputProperty>
      <!-- Pushed at once, so that Edit > Undo of a macro's edit reaches the filter. -->
      <StringVectorProperty name="Edits" command="SetEdits" number_of_elements="1" default_values="" immediate_update="1">
        <Hints>
          <Widget type="multi_line"/>
        </Hints>
        <Documentation>The edits: the text of an edits file (JSON, docs/formats.md), as the TopoRoot macros write it. Empty: none.</Documentation>
      </StringVectorProperty>
      <OutputPort name="Hierarchy" index="0"/>
      <OutputPort name="Edits Report" index="1"/>
      <Hints>
        <ShowInMenu category="TopoRoot"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
