<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TopoRootRootWhorls" class="vtkRootWhorls" label="TopoRoot Root Whorls">
      <Documentation short_help="Whorls of nodal roots and the soil plane of a root hierarchy.">
        Clusters the nodal roots along their stem into whorls (by their nodes, where the line
        of their first stem radius meets the stem's axis) and finds the soil plane where
        first-order laterals start in numbers along the growth direction. Outputs: the
        hierarchy with cell data Whorl and AboveSoil; the whorls table; the whorls' centroids
        as points (show them as glyphs, scaled by NodalRoots); the soil plane as a square.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A hierarchy: TopoRoot Root Hierarchy, TopoRoot Hierarchy Edits or the RSML reader.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="BandwidthFactor" command="SetBandwidthFactor" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0.001" max="100"/>
        <Documentation>The width of the kernel over the nodes along the stem, in stem radii.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Clustering" command="SetClustering" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Modes"/>
          <Entry value="1" text="Mixture"/>
        </EnumerationDomain>
        <Documentation>How nodes are grouped: the modes of their density (a kernel Bandwidth Factor wide), or a Gaussian mixture whose number of whorls and spread come from the nodes (BIC; Benchmarks/results/whorls.md compares them).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseInputWhorls" command="SetUseInputWhorls" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Describe the input's own cell array Whorl (a ground truth) instead of clustering.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FindSoilPlane" command="SetFindSoilPlane" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Look for the soil plane when none is given.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseGivenSoilPlane" command="SetUseGivenSoilPlane" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Use the soil plane given below instead of finding it.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SoilPlane" command="SetSoilPlane" number_of_elements="6" default_values="0 0 0 0 0 1">
        <Documentation>The soil plane by hand: a point (x, y, z) and a normal (nx, ny, nz).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SoilBandwidthFactor" command="SetSoilBandwidthFactor" number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="100"/>
        <Documentation>The smoothing of the first-order laterals' emergence along the growth direction, in stem radii.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Hierarchy" index="0"/>
      <OutputPort name="Whorls" index="1"/>
      <OutputPort name="Whorl Centroids" index="2"/>
      <OutputPort name="Soil Plane" index="3"/>
      <Hints>
        <ShowInMenu category="TopoRoot"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
