<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TopoRootRootTraits" class="vtkRootTraits" label="TopoRoot Root Traits">
      <Documentation short_help="Traits per level, per root and of the whole root system (thesis 3.4.4).">
        Three tables: one row per level group (stem, nodal, lateral 1 .. , laterals, all
        roots) with counts, lengths, radii and diameters, tortuosity, emergence, midpoint and
        tip angles and children; one row per root (with its level's name); one row of
        whole-system traits (depth, width, convex hull volume, and with a segmentation its
        volume and surface area). World units and degrees; nan where a value has no meaning
        (a stem's angles, volume without a segmentation).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A hierarchy: TopoRoot Root Hierarchy or the RSML reader.</Documentation>
      </InputProperty>
      <InputProperty name="Segmentation" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional: the segmentation (Label), for volume and surface area.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="EmergenceFraction" command="SetEmergenceFraction" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0.001" max="1"/>
        <Documentation>The emergence angle is measured at this fraction of a root's length.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MidpointFraction" command="SetMidpointFraction" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0.001" max="1"/>
        <Documentation>The midpoint angle is measured at this fraction of a root's length.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Levels" index="0"/>
      <OutputPort name="Roots" index="1"/>
      <OutputPort name="System" index="2"/>
      <Hints>
        <ShowInMenu category="TopoRoot"/>
        <View type="SpreadSheetView"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
