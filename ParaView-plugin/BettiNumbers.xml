<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TopoRootBettiNumbers" class="vtkBettiNumbers" label="TopoRoot Betti Numbers">
      <Documentation short_help="Components, handles and cavities of a thresholded image."
                     long_help="Betti numbers of the shape {voxels with scalar >= Threshold}.">
        Counts the connected components (Beta0), handles (Beta1) and cavities (Beta2) of
        the voxel shape made of the voxels whose selected scalar is at least Threshold,
        and its Euler characteristic. The image border is treated as background. With
        connectivity 26 the shape is the union of closed voxel cubes (6-connected
        background); with 6 the shape is 6-connected (26-connected background). The
        output is a one-row table; the numbers are also in its field data.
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
        <Documentation>A 3D image with a grayscale or mask point array.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" label="Scalars"
                            command="SetInputArrayToProcess" number_of_elements="5"
                            element_types="0 0 0 0 2" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The array whose values are thresholded.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Threshold" command="SetThreshold"
                            number_of_elements="1" default_values="0.5">
        <ArrayRangeDomain name="range">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
            <Property name="SelectInputScalars" function="ArraySelection"/>
          </RequiredProperties>
        </ArrayRangeDomain>
        <Documentation>Voxels with a value at or above this threshold form the shape.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Connectivity" command="SetConnectivity"
                         number_of_elements="1" default_values="26">
        <EnumerationDomain name="enum">
          <Entry value="26" text="26 (background 6)"/>
          <Entry value="6" text="6 (background 26)"/>
        </EnumerationDomain>
        <Documentation>Voxel connectivity of the shape; the background takes the other one.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TopoRoot"/>
        <View type="SpreadSheetView"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
