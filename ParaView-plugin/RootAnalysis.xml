<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TopoRootRootAnalysis" class="vtkRootAnalysis" label="TopoRoot Root Analysis">
      <Documentation short_help="The whole TopoRoot analysis: grayscale image in, hierarchy and traits out."
                     long_help="Hollow stem filling, topological simplification, skeleton, cycle breaking, hierarchy and traits in one filter.">
        One click on a loaded CT stack: downsampling (optional), hollow stem filling,
        topological simplification, the curve skeleton, cycle breaking, the hierarchy (stem,
        nodal roots, laterals of each order, coloured by level) and the traits. S is Otsu's
        threshold and N and K come from the histogram unless set. Outputs: Segmentation,
        Skeleton, Hierarchy, Level traits, Root traits, System traits, Steps (seconds and
        peak memory of each step).
      </Documentation>
      <OutputPort name="Segmentation" index="0"/>
      <OutputPort name="Skeleton" index="1"/>
      <OutputPort name="Hierarchy" index="2"/>
      <OutputPort name="Level Traits" index="3"/>
      <OutputPort name="Root Traits" index="4"/>
      <OutputPort name="System Traits" index="5"/>
      <OutputPort name="Steps" index="6"/>
      <OutputPort name="Whorls" index="7"/>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
        <Documentation>A 3D grayscale image of a root system (bright = root).</Documentation>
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
      <IntVectorProperty name="DownsampleFactor" command="SetDownsampleFactor" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="8"/>
        <Documentation>Average d x d x d blocks first (the original tool's --d); 1 keeps the full resolution.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AutomaticShapeThreshold" command="SetAutomaticShapeThreshold" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Choose S by Otsu's method (the split of the histogram into two classes of largest between-class variance).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ShapeThreshold" command="SetShapeThreshold" number_of_elements="1" default_values="0.5">
        <ArrayRangeDomain name="range">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
            <Property name="SelectInputScalars" function="ArraySelection"/>
          </RequiredProperties>
        </ArrayRangeDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AutomaticShapeThreshold" value="0"/>
        </Hints>
        <Documentation>S: voxels at or above it form the root shape.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AutomaticNeighbourhoodThreshold" command="SetAutomaticNeighbourhoodThreshold" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Choose N from the histogram (the first value below S where the CDF drops by 0.01, at least mode + 3 levels).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NeighbourhoodThreshold" command="SetNeighbourhoodThreshold" number_of_elements="1" default_values="0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AutomaticNeighbourhoodThreshold" value="0"/>
        </Hints>
        <Documentation>N &lt;= S: what lies in {I &gt;= N} may be filled in (and closes hollow stems).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AutomaticKernelThreshold" command="SetAutomaticKernelThreshold" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Choose K from the histogram (the first value above S where the CDF rises by 0.001).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="KernelThreshold" command="SetKernelThreshold" number_of_elements="1" default_values="1">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AutomaticKernelThreshold" value="0"/>
        </Hints>
        <Documentation>K &gt;= S: {I &gt;= K} is never cut.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FillHollow" command="SetFillHollow" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Fill hollow stems before the simplification (thesis 3.4.1).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BridgeRounds" command="SetBridgeRounds" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10"/>
        <Documentation>Rounds of bridge refinement in the simplification (0 disables).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimeLimit" command="SetTimeLimit" number_of_elements="1" default_values="60" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Seconds for the simplification's solve; past it, large pieces get the local search.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Connectivity" command="SetConnectivity" number_of_elements="1" default_values="26" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="26" text="26 (shape) / 6 (background)"/>
          <Entry value="6" text="6 (shape) / 26 (background)"/>
        </EnumerationDomain>
        <Documentation>Digital connectivity of the shape.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PruneRatio" command="SetPruneRatio" number_of_elements="1" default_values="0.75" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="5"/>
        <Documentation>Skeleton: end branches protruding less than this times the junction radius are pruned.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumLength" command="SetMinimumLength" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Skeleton: end branches protruding less than this (world units) are pruned.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NoiseVoxels" command="SetNoiseVoxels" number_of_elements="1" default_values="3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="20"/>
        <Documentation>Skeleton: end branches protruding less than this many voxels are pruned.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumAspectRatio" command="SetMinimumAspectRatio" number_of_elements="1" default_values="5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="50"/>
        <Documentation>Skeleton: end branches protruding less than this many times their own radius are bumps and pruned.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Resolution" command="SetResolution" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Skeleton: the smallest detail the scan resolves (world units; 0: the voxel size). For a scan resampled finer than it was taken: NoiseVoxels then counts in this unit, and the aspect rules take radii of at least this.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Lambda" command="SetLambda" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Cycle breaking: weight of the distance to the stem against the angle.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StemLowerFraction" command="SetStemLowerFraction" number_of_elements="1" default_values="0.2" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Stem: points at least this fraction of the thickest radius.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StemUpperFraction" command="SetStemUpperFraction" number_of_elements="1" default_values="0.9" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Stem: its part must reach this fraction of the thickest radius.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StemRegionFactor" command="SetStemRegionFactor" number_of_elements="1" default_values="1.6" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1"/>
        <Documentation>Stem region: within this many local radii of the stem path (thesis: 1.6).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Continuation" command="SetContinuation" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Geometry"/>
          <Entry value="1" text="Reach (thesis)"/>
        </EnumerationDomain>
        <Documentation>Which child continues a root at a junction: the one that best continues its direction and thickness, or the thesis' deepest child (ties by the farthest reach).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="StemEnd" command="SetStemEnd" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Profile"/>
          <Entry value="1" text="Threshold (thesis)"/>
        </EnumerationDomain>
        <Documentation>Where the stem ends: where its radius profile drops (the path having run on into thinner roots), or the whole longest path through points at least StemLowerFraction of the thickest (the thesis' stem, as the original tool does).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Taproot" command="SetTaproot" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>A taproot system (dicots): the primary root instead of a stem.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MultipleTillers" command="SetMultipleTillers" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>A stem in every thick part (several tillers, e.g. sorghum).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="GrowthDirection" command="SetGrowthDirection" number_of_elements="3" default_values="0 0 0" panel_visibility="advanced">
        <Documentation>Direction of growth; (0, 0, 0) takes it from the stem, from its free end towards the roots.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="WhorlBandwidthFactor" command="SetWhorlBandwidthFactor" number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="100"/>
        <Documentation>Whorls: the width of the kernel over the nodal roots' nodes along the stem, in stem radii.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="WhorlClustering" command="SetWhorlClustering" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Modes"/>
          <Entry value="1" text="Mixture"/>
        </EnumerationDomain>
        <Documentation>Whorls: the modes of the nodes' density, or a Gaussian mixture whose number of whorls comes from the nodes (BIC).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseGivenSoilPlane" command="SetUseGivenSoilPlane" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Use the soil plane given below instead of finding it from the first-order laterals.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SoilPlane" command="SetSoilPlane" number_of_elements="6" default_values="0 0 0 0 0 1" panel_visibility="advanced">
        <Documentation>The soil plane by hand: a point (x, y, z) and a normal (nx, ny, nz); used with Use Given Soil Plane.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="Edits" command="SetEdits" number_of_elements="1" default_values="" panel_visibility="advanced">
        <Hints>
          <Widget type="multi_line"/>
        </Hints>
        <Documentation>Corrections by hand: the text of an edits file (JSON, docs/formats.md), applied to the hierarchy before the whorls and traits. Edits made on another sample are refused. The TopoRoot edit macros fill a TopoRoot Hierarchy Edits filter instead; paste its Edits here to keep them in one filter.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="TopoRoot"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
