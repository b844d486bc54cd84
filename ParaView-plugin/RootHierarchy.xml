<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TopoRootRootHierarchy" class="vtkRootHierarchy" label="TopoRoot Root Hierarchy">
      <Documentation short_help="Stem, nodal roots and laterals of each order on a cycle-free skeleton (thesis 3.4.3).">
        Finds the stem path (the longest path through the thick part of the skeleton) and the
        stem region around it (level 0), then labels every root: nodal roots 1, first-order
        laterals 2, and so on, by associating each parent branch with its deepest child. One
        polyline per root from its base to its tip, with Level, RootId and ParentRootId;
        coloured by Level (the LevelColour array holds the TopoRoot colours: stem dark blue,
        nodal light blue, then green, orange, red, dark red).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A tree: the output of TopoRoot Root Cycle Breaking.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="StemLowerFraction" command="SetStemLowerFraction" number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="0.01" max="1"/>
        <Documentation>A stem runs through points at least this fraction of the thickest point's radius thick.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StemUpperFraction" command="SetStemUpperFraction" number_of_elements="1" default_values="0.9">
        <DoubleRangeDomain name="range" min="0.01" max="1"/>
        <Documentation>A stem reaches this fraction of the thickest radius somewhere.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StemRegionFactor" command="SetStemRegionFactor" number_of_elements="1" default_values="1.6">
        <DoubleRangeDomain name="range" min="1" max="5"/>
        <Documentation>The stem region holds the points within this many local radii of the stem path.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MultipleTillers" command="SetMultipleTillers" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>A stem in every thick part (several tillers, e.g. sorghum).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Continuation" command="SetContinuation" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Geometry"/>
          <Entry value="1" text="Reach (thesis)"/>
        </EnumerationDomain>
        <Documentation>Which child continues a root at a junction: the one that best continues its direction and thickness, or the thesis' deepest child (ties by the farthest reach).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="StemEnd" command="SetStemEnd" number_of_elements="1" default_values="0">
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
      <DoubleVectorProperty name="GrowthDirection" command="SetGrowthDirection" number_of_elements="3" default_values="0 0 0">
        <Documentation>Direction of growth; 0 0 0 takes it from the stem, from its free end towards the roots.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="TopoRoot"/>
        <ColorArray name="Level"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
