<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="DenseCorrIsopointEvaluator" class="vtkDCIsopointEvaluator" label="DC Isopoint Evaluator">
      <Documentation short_help="Measures a dense correspondence: isopoint error, and error against ground truth."
                     long_help="Stage 6 of densecorr: isocurves of geodesic distance from a seed on the source, their isopoints carried through the map, and the isopoint error on the deformed target; with ground truth, Kim et al. 2011's geodesic error.">
        Takes the two outputs of a dense correspondence (source_to_target and target_to_source,
        as densecorr map writes them). The geodesic distance from the seed on the source gives
        NumberOfIsocurves isocurves, evenly spaced between 0 and the largest distance. Their
        isopoints (edge crossings, or vertices on a level) are carried to the target: a vertex
        through the map, an edge point by blending the images of its edge's two ends at the
        same ratio and projecting onto the target. The deformed target has every target vertex
        at its image on the source; the isopoint error is the distance between a source
        isopoint and its carried point on the deformed target. Output 0 (source isopoints) and
        1 (target isopoints) are vertices with the point arrays IsopointError and Isocurve;
        output 0 carries the summary as field data (IsocurveLevels, IsopointErrorMean, Median,
        Max, SourceArea, SeedPoint, and the GroundTruth* figures). Output 2 is the deformed
        target with VertexColor (the source's position colours carried through the map) and
        TargetPosition; output 3 the deformed source (source vertices at their images) with
        VertexColor, SeedDistance and, with ground truth, GroundTruthError.
      </Documentation>
      <InputProperty name="SourceToTarget" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          The source mesh with the point arrays TargetCellId, TargetBarycentric and TargetPoint
          (source_to_target.vtp).
        </Documentation>
      </InputProperty>
      <InputProperty name="TargetToSource" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          The target mesh with the point arrays SourceCellId, SourceBarycentric and SourcePoint
          (target_to_source.vtp).
        </Documentation>
      </InputProperty>
      <InputProperty name="SourceLandmarks" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>The source mesh's landmarks as data, in place of LandmarkFileName, to name the seed.</Documentation>
      </InputProperty>
      <StringVectorProperty name="LandmarkFileName" command="SetLandmarkFileName" number_of_elements="1">
        <FileListDomain name="files"/>
        <Hints>
          <FileChooser extensions="json" file_description="densecorr landmark files"/>
        </Hints>
        <Documentation>
          The *.landmarks.json file of the pair; the seed is the source location of one of its
          landmarks. Leave empty to seed at SeedVertex (or vertex 0).
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="SeedLandmark" command="SetSeedLandmark" number_of_elements="1" default_values="">
        <Documentation>
          The name of the landmark to seed at; empty: the first landmark of the file.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="SeedVertex" command="SetSeedVertex" number_of_elements="1" default_values="-1">
        <IntRangeDomain name="range" min="-1"/>
        <Documentation>
          A source vertex to seed at, overriding the landmark; -1: none.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfIsocurves" command="SetNumberOfIsocurves" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>
          How many isocurves: levels k max / (n + 1) for k = 1 .. n, where max is the largest
          distance from the seed.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DistanceMethod" command="SetDistanceMethod" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Automatic"/>
          <Entry value="1" text="Exact"/>
          <Entry value="2" text="Heat"/>
        </EnumerationDomain>
        <Documentation>
          How the distance from the seed is computed: Exact polyhedral geodesics (CGAL, Xin and
          Wang), the Heat method (CGAL, intrinsic Delaunay; from the seed's nearest vertex,
          about 17 times faster, within about 1% of the largest distance on average), or
          Automatic: exact up to 20000 triangles, heat beyond.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="GroundTruthFileName" command="SetGroundTruthFileName" number_of_elements="1">
        <FileListDomain name="files"/>
        <Hints>
          <FileChooser extensions="csv" file_description="densecorr ground-truth files"/>
        </Hints>
        <Documentation>
          A ground-truth CSV (target_cell,b0,b1,b2: the true target location of each source
          vertex). When given, the error of each sampled source vertex is the exact geodesic
          distance on the target between its image and its true point, over sqrt(target area).
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="GroundTruthSampleSize" command="SetGroundTruthSampleSize" number_of_elements="1" default_values="1000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          Source vertices measured against ground truth at most; beyond it a reproducible random
          sample is taken. 0 measures all. Each one costs an exact geodesic search on the target
          over a patch as large as the error (milliseconds for small errors).
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Seed">
        <Property name="LandmarkFileName"/>
        <Property name="SeedLandmark"/>
        <Property name="SeedVertex"/>
      </PropertyGroup>
      <PropertyGroup label="Isocurves">
        <Property name="NumberOfIsocurves"/>
        <Property name="DistanceMethod"/>
      </PropertyGroup>
      <PropertyGroup label="Ground Truth">
        <Property name="GroundTruthFileName"/>
        <Property name="GroundTruthSampleSize"/>
      </PropertyGroup>
      <OutputPort name="source_isopoints" index="0"/>
      <OutputPort name="target_isopoints" index="1"/>
      <OutputPort name="deformed_target" index="2"/>
      <OutputPort name="deformed_source" index="3"/>
      <Hints>
        <ShowInMenu category="Dense Correspondence"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
