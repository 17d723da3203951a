<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="DenseCorrAttributeTransfer" class="vtkDCAttributeTransfer" label="DC Attribute Transfer">
      <Documentation short_help="Carries point and cell arrays from one mesh to the other through a map."
                     long_help="Carries the arrays of a mesh (segment labels, a thickness, colours) through densecorr's map onto the other mesh.">
        Takes the mesh whose arrays are carried (the very mesh that was mapped, with arrays of its
        own) and the other mesh's mapping file (target_to_source.vtp to carry from the source to
        the target, source_to_target.vtp the other way). The output is that other mesh with the
        arrays, under the same names and types. Point arrays are interpolated at each image
        (barycentric weights); integer arrays, such as labels, take the value of the nearest
        corner instead and are never blended. Cell arrays come from the triangle under the image
        of each triangle's centre. With Transfer Texture Coordinates on, the mesh's texture
        coordinates are carried too (only they, unless arrays are chosen), blended, as the
        output's texture coordinates: a textured mesh gives its texture to the other.
      </Documentation>
      <InputProperty name="Mesh" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="any"/>
        <Documentation>The mesh whose arrays are carried: the mesh that was mapped, with its arrays.</Documentation>
      </InputProperty>
      <InputProperty name="Map" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          The other mesh's mapping file: a mesh with SourceCellId, SourceBarycentric and
          SourcePoint (or the Target ones), as densecorr map writes it.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="ArrayNames" command="AddArrayName" clean_command="ClearArrayNames" repeat_command="1" number_of_elements_per_command="1">
        <ArrayListDomain name="array_list" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Mesh" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The point or cell arrays of the mesh to carry; none chosen, every numeric point and cell
          array but the map's own (with Transfer Texture Coordinates on, none but the texture
          coordinates).
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="TransferTextureCoordinates" command="SetTransferTextureCoordinates" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Carry the mesh's texture coordinates (its active point TCoords), interpolated
          barycentrically, as the output's texture coordinates, so that the mesh's texture shows
          on the other mesh; only them unless Array Names chooses others too. The mesh must have
          them: a .vtp or .vtk with point TCoords, or an .obj whose faces give each vertex one vt
          (an .obj with texture seams, a vertex with several vt, has none per point, and the
          error says which vertex).
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Carried Arrays">
        <Property name="ArrayNames"/>
        <Property name="TransferTextureCoordinates"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Dense Correspondence"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
