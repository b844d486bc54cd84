<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TopoRootRootSkeleton" class="vtkRootSkeleton" label="TopoRoot Root Skeleton">
      <Documentation short_help="Curve skeleton with radius of a binary root segmentation.">
        Thins a binary mask (e.g. the Label array of TopoRoot Topological Simplification)
        to one-voxel-thin curves in the middle of the shape, keeping its topology, and turns
        them into one polyline per branch with the local radius (distance to the background)
        at every point. End branches that reach less than PruneRatio times the junction
        radius beyond the junction's ball, or less than MinimumLength or NoiseVoxels voxels, are pruned. Junctions,
        ends, branches, components, cycles and the total length are in the field data.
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
        <Documentation>A 3D binary mask (0 and one positive value).</Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" label="Mask"
                            command="SetInputArrayToProcess" number_of_elements="5"
                            element_types="0 0 0 0 2" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The mask array (Label for a TopoRoot segmentation).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="PruneRatio" command="SetPruneRatio" number_of_elements="1" default_values="0.75">
        <DoubleRangeDomain name="range" min="0" max="5"/>
        <Documentation>End branches protruding less than this times the junction radius are pruned (0 keeps all).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumLength" command="SetMinimumLength" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>End branches protruding less than this (world units) are pruned too.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NoiseVoxels" command="SetNoiseVoxels" number_of_elements="1" default_values="3">
        <DoubleRangeDomain name="range" min="0" max="20"/>
        <Documentation>End branches protruding less than this many voxels are surface noise and pruned.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumAspectRatio" command="SetMinimumAspectRatio" number_of_elements="1" default_values="5">
        <DoubleRangeDomain name="range" min="0" max="50"/>
        <Documentation>End branches protruding less than this many times their own radius are bumps of the surface and pruned.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Resolution" command="SetResolution" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The smallest detail the scan resolves (world units; 0: the voxel size). For a scan resampled finer than it was taken: NoiseVoxels then counts in this unit, and the aspect rule takes radii of at least this.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothingIterations" command="SetSmoothingIterations" number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="50"/>
        <Documentation>Passes of smoothing of branch points (ends and junctions stay).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Connectivity" command="SetConnectivity" number_of_elements="1" default_values="26">
        <EnumerationDomain name="enum">
          <Entry value="26" text="26 (background 6)"/>
          <Entry value="6" text="6 (background 26)"/>
        </EnumerationDomain>
        <Documentation>Voxel connectivity of the shape and the skeleton.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TopoRoot"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
