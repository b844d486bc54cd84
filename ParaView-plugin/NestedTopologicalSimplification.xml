<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TopoRootNestedTopologicalSimplification" class="vtkNestedTopologicalSimplification"
                 label="TopoRoot Nested Topological Simplification">
      <Documentation short_help="Simplifies the topology of nested shapes, keeping them nested."
                     long_help="Topological simplification of a nested sequence of shapes (level sets, tissue layers, a growing root over time).">
        Every shape of T1 in T2 in ... in Tn loses as many components, handles and cavities
        as possible with the least geometric change, and the results stay nested. The shapes
        are level sets {I &gt;= level} of the input (Levels), a nesting-index image (per voxel
        the first shape holding it), or one binary mask per connected input, innermost first.
        Output 0 is the simplified nesting index (NestingIndex: colour it as a label map);
        output 1 a table with, per shape, the Betti numbers before and after and the
        geometric cost, and the totals.
      </Documentation>
      <OutputPort name="Nesting Index" index="0"/>
      <OutputPort name="Shapes" index="1"/>
      <InputProperty name="Input" command="AddInputConnection" clean_command="RemoveAllInputs"
                     multiple_input="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
        <Documentation>A 3D image (grayscale or nesting index), or several binary masks of one grid, innermost first.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputScalars" label="Scalars"
                            command="SetInputArrayToProcess" number_of_elements="5"
                            element_types="0 0 0 0 2" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The array of the (first) input: grayscale, nesting index or the first mask.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="InputMode" command="SetInputMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Level sets of the image"/>
          <Entry value="1" text="Nesting index"/>
          <Entry value="2" text="Masks (one per input)"/>
        </EnumerationDomain>
        <Documentation>How the shapes are read from the input.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Levels" label="Levels" command="SetLevel" set_number_command="SetNumberOfLevels"
                            number_of_elements="0" number_of_elements_per_command="1" repeat_command="1"
                            use_index="1">
        <ArrayRangeDomain name="scalar_range">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
            <Property name="SelectInputScalars" function="ArraySelection"/>
          </RequiredProperties>
        </ArrayRangeDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="InputMode" value="0"/>
        </Hints>
        <Documentation>Level sets: the levels, in any order; the shape of the highest level is the innermost.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Strategy" command="SetStrategy" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Beam search"/>
          <Entry value="1" text="Propagation"/>
          <Entry value="2" text="Optimal search"/>
        </EnumerationDomain>
        <Documentation>How a conflict-free labelling is searched: beam search (best balance), propagation from every shape (fast on short sequences), or the optimal state-space search (exponential in the worst case).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BeamWidth" command="SetBeamWidth" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Strategy" value="0"/>
        </Hints>
        <Documentation>Beam search: states kept at once (1 is usually close to optimal).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimeLimit" command="SetTimeLimit" number_of_elements="1" default_values="600">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Seconds for the search; past them the best nested result found is kept.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ConflictChoice" command="SetConflictChoice" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Largest difference"/>
          <Entry value="1" text="Smallest difference"/>
        </EnumerationDomain>
        <Documentation>Search: which conflict a state is split on, by the difference between the label flips its two resolutions need. Changes the search order, not what optimal search finds.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GeometricCost" command="SetGeometricCost" number_of_elements="1" default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="3" text="Automatic"/>
          <Entry value="0" text="Unit (voxel count)"/>
          <Entry value="1" text="Intensity distance |I - level|"/>
          <Entry value="2" text="Gradient magnitude"/>
        </EnumerationDomain>
        <Documentation>What changing a voxel costs. Automatic: |I - level| for level sets, unit for masks and nesting indices.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseKernelThreshold" command="SetUseKernelThreshold" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="InputMode" value="0"/>
        </Hints>
        <Documentation>Level sets: protect {I &gt;= K} (otherwise one brightest voxel is the kernel).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="KernelThreshold" command="SetKernelThreshold" number_of_elements="1" default_values="0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="UseKernelThreshold" value="1"/>
        </Hints>
        <Documentation>K, at least the highest level: {I &gt;= K} is never cut.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseNeighbourhoodThreshold" command="SetUseNeighbourhoodThreshold" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="InputMode" value="0"/>
        </Hints>
        <Documentation>Level sets: fill only inside {I &gt;= N} (otherwise anywhere in the grid).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NeighbourhoodThreshold" command="SetNeighbourhoodThreshold" number_of_elements="1" default_values="0">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="UseNeighbourhoodThreshold" value="1"/>
        </Hints>
        <Documentation>N, at most the lowest level: nothing outside {I &gt;= N} is filled.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="KernelArrayName" command="SetKernelArrayName" number_of_elements="1" default_values=""
                            panel_visibility="advanced">
        <Documentation>Optional point array (nonzero = in) of the first input that is never cut; inside the innermost shape.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="NeighbourhoodArrayName" command="SetNeighbourhoodArrayName" number_of_elements="1"
                            default_values="" panel_visibility="advanced">
        <Documentation>Optional point array (nonzero = in) of the first input outside which nothing is filled; holds the outermost shape.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Connectivity" command="SetConnectivity" number_of_elements="1" default_values="26">
        <EnumerationDomain name="enum">
          <Entry value="26" text="26 (background 6)"/>
          <Entry value="6" text="6 (background 26)"/>
        </EnumerationDomain>
        <Documentation>Voxel connectivity of the shapes.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ExactLimit" command="SetExactLimit" number_of_elements="1"
                         default_values="20" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="30"/>
        <Documentation>Pieces of a shape's labelling problem with at most this many cuts and fills are solved exactly.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BridgeRounds" command="SetBridgeRounds" number_of_elements="1"
                         default_values="2" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="10"/>
        <Documentation>Rounds of bridge refinement of each shape's own solution (0 disables).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TopoRoot"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
