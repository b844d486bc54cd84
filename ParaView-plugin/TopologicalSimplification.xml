<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TopoRootTopologicalSimplification" class="vtkTopologicalSimplification"
                 label="TopoRoot Topological Simplification">
      <Documentation short_help="Removes islands, handles and cavities with the least geometric change."
                     long_help="Topological simplification by global optimisation over candidate cuts and fills.">
        Thresholds the image at S and removes as many components, handles and cavities as
        possible while changing the shape as little as possible, choosing globally among
        candidate cuts (inside the shape but outside the kernel {I &gt;= K}) and fills (outside
        the shape but inside the neighbourhood {I &gt;= N}). N and K are taken from the
        histogram unless set. Output 0 is the segmentation (Label, Edit); output 1 the
        candidate map (0 background, 1 kernel, 2 cut kept, 3 cut removed, 4 fill added,
        5 fill rejected). Betti numbers before and after, the geometric cost and solver
        statistics are in the field data.
      </Documentation>
      <OutputPort name="Segmentation" index="0"/>
      <OutputPort name="Candidates" index="1"/>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
        <Documentation>A 3D grayscale image (bright = shape).</Documentation>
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
        <Documentation>Voxels at or above S form the shape.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CandidateMethod" command="SetCandidateMethod"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Thresholds (N, K)"/>
          <Entry value="1" text="Masks (arrays)"/>
          <Entry value="2" text="Morphological (opening, closing)"/>
        </EnumerationDomain>
        <Documentation>How candidate cuts and fills are made.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AutomaticNeighbourhoodThreshold" command="SetAutomaticNeighbourhoodThreshold"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CandidateMethod" value="0"/>
        </Hints>
        <Documentation>Choose N from the histogram: the first value below S where the CDF drops by 0.01, at least mode + 3.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NeighbourhoodThreshold"
                            command="SetNeighbourhoodThreshold" number_of_elements="1" default_values="0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AutomaticNeighbourhoodThreshold" value="0"/>
        </Hints>
        <Documentation>N &lt;= S: what lies in {I &gt;= N} may be filled in.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AutomaticKernelThreshold" command="SetAutomaticKernelThreshold"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CandidateMethod" value="0"/>
        </Hints>
        <Documentation>Choose K from the histogram: the first value above S where the CDF rises by 0.001.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="KernelThreshold"
                            command="SetKernelThreshold" number_of_elements="1" default_values="1">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AutomaticKernelThreshold" value="0"/>
        </Hints>
        <Documentation>K &gt;= S: {I &gt;= K} is never cut.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="KernelArrayName" command="SetKernelArrayName" number_of_elements="1" default_values="">
        <ArrayListDomain name="array_list" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CandidateMethod" value="1"/>
        </Hints>
        <Documentation>Masks method: point array whose nonzero voxels seed the kernel.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="NeighbourhoodArrayName" command="SetNeighbourhoodArrayName" number_of_elements="1" default_values="">
        <ArrayListDomain name="array_list" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CandidateMethod" value="1"/>
        </Hints>
        <Documentation>Masks method: point array whose nonzero voxels form the neighbourhood.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="MorphologicalRadius" command="SetMorphologicalRadius"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="CandidateMethod" value="2"/>
        </Hints>
        <Documentation>Morphological method: radius of the ball, in world units.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Global (cuts and fills)"/>
          <Entry value="1" text="Cut only"/>
          <Entry value="2" text="Fill only"/>
          <Entry value="3" text="Greedy"/>
        </EnumerationDomain>
        <Documentation>Global optimisation, or one of the baselines for comparison.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GeometricCost" command="SetGeometricCost" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Unit (voxel count)"/>
          <Entry value="1" text="Intensity distance |I - S|"/>
          <Entry value="2" text="Gradient magnitude"/>
        </EnumerationDomain>
        <Documentation>What changing a voxel costs.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Connectivity" command="SetConnectivity" number_of_elements="1" default_values="26">
        <EnumerationDomain name="enum">
          <Entry value="26" text="26 (background 6)"/>
          <Entry value="6" text="6 (background 26)"/>
        </EnumerationDomain>
        <Documentation>Voxel connectivity of the shape.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ExactLimit" command="SetExactLimit" number_of_elements="1"
                         default_values="20" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="30"/>
        <Documentation>Pieces of the labelling problem with at most this many cuts and fills are solved exactly.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BridgeRounds" command="SetBridgeRounds" number_of_elements="1"
                         default_values="2" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10"/>
        <Documentation>Rounds of bridge refinement: rejected fills that touch two components give up their cheapest path between them as a candidate of its own (0 disables).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GenerateEdit" command="SetGenerateEdit" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Add the Edit array (+1 filled, -1 cut) to the segmentation (a byte per voxel).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GenerateCandidateMap" command="SetGenerateCandidateMap" number_of_elements="1"
                         default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Fill the second output with the Candidate and NodeId arrays (5 bytes per voxel); off leaves only its field data, for large scans.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="WindowSize" command="SetWindowSize" number_of_elements="1"
                         default_values="12" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="20"/>
        <Documentation>Larger pieces: free nodes re-optimised at once by the local search.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimeLimit" command="SetTimeLimit" number_of_elements="1"
                            default_values="60" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Seconds for the local search over all large pieces.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Thresholds">
        <Property name="ShapeThreshold"/>
        <Property name="AutomaticNeighbourhoodThreshold"/>
        <Property name="NeighbourhoodThreshold"/>
        <Property name="AutomaticKernelThreshold"/>
        <Property name="KernelThreshold"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="TopoRoot"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
