<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="TopoRootRSMLReader" class="vtkRSMLReader" label="TopoRoot RSML Reader">
      <Documentation short_help="Reads an RSML root system as a TopoRoot hierarchy.">
        Every root becomes a polyline (base to tip) with Level, RootId, ParentRootId and
        Radius (from its diameter function); real files that break the schema, and 2D files,
        are read too.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The .rsml file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="rsml" file_description="RSML root system (TopoRoot)"/>
        <ShowInMenu category="TopoRoot"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="TopoRootPLYReader" class="vtkTopoRootPLYReader" label="TopoRoot PLY Skeleton Reader">
      <Documentation short_help="Reads a skeleton written by the original TopoRoot tool.">
        The ASCII PLY skeleton (vertices with level and radius, edges) and, when present, its
        annotation file (stem path and stem region), ready for cycle breaking and hierarchy.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The .ply skeleton of the original TopoRoot.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ReadAnnotations" command="SetReadAnnotations" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Also read name-annotations.txt beside name.ply.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TopoRoot"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="writers">
    <WriterProxy name="TopoRootRSMLWriter" class="vtkRSMLWriter" label="TopoRoot RSML Writer">
      <Documentation short_help="Writes a TopoRoot hierarchy as RSML 1.">
        Nested roots with polylines, a diameter function and a level property, valid against
        the RSML schema.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A hierarchy: TopoRoot Root Hierarchy, Root Analysis (its Hierarchy output) or the RSML reader.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The .rsml file to write (written whole, to a temporary name then renamed).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="Unit" command="SetUnit" number_of_elements="1" default_values="pixel">
        <Documentation>Unit of the coordinates, recorded in the RSML metadata (pixel, mm, cm, ...).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Resolution" command="SetResolution" number_of_elements="1" default_values="1">
        <Documentation>Units per coordinate, recorded in the RSML metadata.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <WriterFactory extensions="rsml" file_description="RSML root system (TopoRoot)"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
