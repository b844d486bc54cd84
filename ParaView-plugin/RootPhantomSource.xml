<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="TopoRootRootPhantom" class="vtkRootPhantomSource" label="TopoRoot Root Phantom">
      <Documentation short_help="A synthetic maize root crown image with its ground-truth hierarchy (thesis 3.5.1).">
        Generates a maize root crown after the thesis' protocol (cm, z up: a 2 cm stem, 5-6
        whorls of 31-69 nodal roots tapering from 0.3 to 0.1 cm, laterals of 0.04 cm and fine
        laterals of 0.02 cm every 0.3-0.7 cm), or renders an RSML file's architecture, as a
        signed distance image (positive inside, world units) with uniform noise of amplitude
        e. Output 0 is the image (SignedDistance; analyse it with S = -h/4, N = -h, K = 0 for voxels of h); output 1 the ground
        truth hierarchy (for TopoRoot Root Traits or the RSML writer).
      </Documentation>
      <OutputPort name="Image" index="0"/>
      <OutputPort name="Truth" index="1"/>
      <IntVectorProperty name="Species" command="SetSpecies" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Protocol (thesis)"/>
          <Entry value="1" text="Maize"/>
          <Entry value="2" text="Taproot"/>
        </EnumerationDomain>
        <Documentation>The thesis' protocol crown, or a plant at its real size whose sizes, counts and angles are drawn per seed (maize: stem of 2.5-4 mm radius, nodal roots 4-6 times thinner, short top-whorl nodal roots, laterals reaching beyond their parent; taproot: laterals ending deeper than the primary root).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ExcavationDepth" command="SetExcavationDepth" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Maize and Taproot: cut every root this far below the seed (cm), as an excavated crown; 0 keeps the whole plant.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TruthLevelsAsGenerated" command="SetTruthLevelsAsGenerated" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Truth levels as generated (the thesis' protocol) instead of by the stem region (a root whose base lies within 1.6 stem radii of the stem's axis is nodal).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed" number_of_elements="1" default_values="1">
        <Documentation>Random seed of the architecture and of the noise.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Whorls" command="SetWhorls" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="20"/>
        <Documentation>Whorls of nodal roots; 0 draws 5 or 6.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SoilLevel" command="SetSoilLevel" number_of_elements="1" default_values="-1">
        <Documentation>The soil surface (protocol phantoms), as a height above the stem's lower end (cm): nodal roots bear laterals only below it. Negative: no soil.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NodalRoots" command="SetNodalRoots" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Nodal roots; 0 draws 31 to 69.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumLevel" command="SetMaximumLevel" number_of_elements="1" default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Nodal roots only"/>
          <Entry value="2" text="With laterals"/>
          <Entry value="3" text="With fine laterals"/>
        </EnumerationDomain>
        <Documentation>The highest level generated.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StemDiameter" command="SetStemDiameter" number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0.01"/>
        <Documentation>Diameter of the stem (cm).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NodalLengthRange" command="SetNodalLengthRange" number_of_elements="2" default_values="7 12">
        <Documentation>Range of nodal root lengths (cm): an excavated crown.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="RSMLFileName" command="SetRSMLFileName" number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Hints>
          <FileChooser extensions="rsml" file_description="RSML files"/>
        </Hints>
        <Documentation>Render this RSML architecture instead of generating one (empty: generate).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="DefaultRadius" command="SetDefaultRadius" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Radius of RSML roots without a diameter; 0 uses one voxel.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="VoxelSize" command="SetVoxelSize" number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0.001"/>
        <Documentation>Voxel size (world units; cm for generated roots).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Noise" command="SetNoise" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="0.2"/>
        <Documentation>Amplitude e of the uniform per-voxel noise added to the distance (the thesis' 0 to 0.08 cm).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Margin" command="SetMargin" number_of_elements="1" default_values="0.3" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Space around the roots (world units).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Band" command="SetBand" number_of_elements="1" default_values="0.25" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001"/>
        <Documentation>Distances are exact within this band around the roots; farther voxels are -Band plus the noise.</Documentation>
      </DoubleVectorProperty>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
