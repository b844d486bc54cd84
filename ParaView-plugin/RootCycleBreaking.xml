<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="TopoRootRootCycleBreaking" class="vtkRootCycleBreaking" label="TopoRoot Root Cycle Breaking">
      <Documentation short_help="Makes a root skeleton a tree by a minimum spanning tree (thesis 3.4.2).">
        Keeps the longest component of the skeleton and breaks its cycles: in the graph of
        junctions and branches, each branch end at a junction is an arc weighted by the angle
        to the straightest other branch there plus Lambda times the junction's distance to
        the stem path (0 at the stem, 1 at the farthest junction). Arcs outside the minimum
        spanning tree are detached, so no branch is broken in the middle. Field data report
        the components and length dropped and the cycles broken.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A skeleton with a point array Radius (TopoRoot Root Skeleton, the TopoRoot PLY reader).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Lambda" command="SetLambda" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>Weight of the distance to the stem (1: the farthest junction weighs like a right-angle kink).</Documentation>
      </DoubleVectorProperty>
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
        <Documentation>The stem region (within this many local radii of the stem path), where arcs are kept first and crossings are not sought.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MultipleTillers" command="SetMultipleTillers" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>A stem in every thick part (several tillers, e.g. sorghum).</Documentation>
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
      <DoubleVectorProperty name="MinimumAspectRatio" command="SetMinimumAspectRatio" number_of_elements="1" default_values="5">
        <DoubleRangeDomain name="range" min="0" max="50"/>
        <Documentation>A detached branch hanging by its other end is removed when shorter than this many times its radius (a piece of a small loop); 0 keeps them.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Resolution" command="SetResolution" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Radii below this count as this in that rule: the smallest detail the scan resolves (world units; 0 takes them as measured).</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="TopoRoot"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
