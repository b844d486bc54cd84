<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="TopoRootImageStackReader" class="vtkImageStackReader"
                 label="TopoRoot Image Stack Reader">
      <Documentation short_help="Reads a 3D image from a folder of 2D slices or a 3D file.">
        Reads a directory of PNG or TIFF slices (natural order), a wildcard pattern such
        as scan/img_*.tif, or a 3D image file (.mha/.mhd, .nrrd/.nhdr, .nii/.nii.gz,
        .vti, legacy .vtk). The pixel type, spacing and origin are kept; the slices of a
        stack are SliceSpacing apart.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName"
                            number_of_elements="1" animateable="0" panel_visibility="default">
        <FileListDomain name="files"/>
        <Hints>
          <UseDirectoryName/>
        </Hints>
        <Documentation>Directory of slices, wildcard pattern, or 3D image file.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="SliceSpacing" command="SetSliceSpacing"
                            number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Distance between consecutive slices of a 2D stack.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="VoxelSize" command="SetVoxelSize"
                            number_of_elements="3" default_values="0 0 0">
        <DoubleRangeDomain name="range" min="0 0 0"/>
        <Documentation>Voxel size (x, y, z, world units) replacing the file's spacing; 0 0 0 keeps the
        file's. Slices carry none: give it to measure in millimetres or centimetres.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="TopoRoot"/>
        <ReaderFactory extensions="mha mhd nrrd nhdr nii nii.gz"
                       file_description="3D image (TopoRoot Image Stack Reader)"/>
        <ReaderFactory filename_patterns="*" is_directory="1"
                       file_description="Folder of PNG/TIFF slices (TopoRoot Image Stack Reader)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
