<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TopoRootHollowStemFill" class="vtkHollowStemFill" label="TopoRoot Hollow Stem Fill">
      <Documentation short_help="Fills the hollow inside of stems and thick roots.">
        At the shape threshold S the stem of a scanned root crown is often only a shell whose
        inside is closed off at a lower threshold N. The filter erodes {I &gt;= N} towards
        {I &gt;= S} keeping its topology, and raises the voxels of the cavities left, and those
        closing them off, to S. Apply it before TopoRoot Topological Simplification.
        VoidsFilled and VoxelsChanged are in the field data.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
        <Documentation>A 3D grayscale image.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" label="Scalars"
                            command="SetInputArrayToProcess" number_of_elements="5"
                            element_types="0 0 0 0 2" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The grayscale array.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="ShapeThreshold"
                            command="SetShapeThreshold" number_of_elements="1" default_values="0.5">
        <ArrayRangeDomain name="range">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
            <Property name="SelectInputScalars" function="ArraySelection"/>
          </RequiredProperties>
        </ArrayRangeDomain>
        <Documentation>The threshold that best captures the root shape.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AutomaticNeighbourhoodThreshold" command="SetAutomaticNeighbourhoodThreshold"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Choose N from the histogram.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NeighbourhoodThreshold"
                            command="SetNeighbourhoodThreshold" number_of_elements="1" default_values="0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AutomaticNeighbourhoodThreshold" value="0"/>
        </Hints>
        <Documentation>N &lt;= S, low enough to close off the hollows.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Connectivity" command="SetConnectivity" number_of_elements="1" default_values="26">
        <EnumerationDomain name="enum">
          <Entry value="26" text="26 (background 6)"/>
          <Entry value="6" text="6 (background 26)"/>
        </EnumerationDomain>
        <Documentation>Voxel connectivity of the shape.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TopoRoot"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
