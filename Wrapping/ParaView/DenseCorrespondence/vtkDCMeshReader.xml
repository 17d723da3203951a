<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="DenseCorrMeshReader" class="vtkDCMeshReader" label="DC Mesh Reader">
      <Documentation short_help="Reads a surface mesh for densecorr."
                     long_help="Reads .vtp, .vtk, .ply, .obj, .stl and .off meshes, triangulated in order as densecorr's formats require.">
        Reads a surface mesh in any format densecorr accepts (.vtp, .vtk, .ply, .obj, .stl, .off).
        Polygons become fans from their first corner, in order, so that face indices match
        densecorr's landmark files; point order is never changed. The mesh is checked for
        problems the pipeline cannot work with. Texture coordinates come as point TCoords: those
        of a .vtp or .vtk file, and those of an .obj whose faces give each vertex one vt.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The mesh file to read.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Validate" command="SetValidate" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Check the mesh and fail on empty meshes, non-finite coordinates, non-manifold or
          misoriented edges, non-manifold vertices and degenerate or duplicate triangles.
          Unreferenced points and several components are reported as warnings. Rarely turned
          off: the later stages need a mesh that passes.
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Checks">
        <Property name="Validate"/>
      </PropertyGroup>
      <Hints>
        <ReaderFactory extensions="off" file_description="OFF mesh for densecorr"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
