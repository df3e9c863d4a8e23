<ServerManagerConfiguration>
  <ProxyGroup name="lattice_parametric_functions">
    <!-- Surfaces for the Trimmed Surface Triangulator; adapted from ParaView's
         ParametricSurfaces plugin (BSD licence), in a group of our own so that loading both
         plugins does not clash. -->
    <Proxy name="Plane" label="Plane" class="vtkParametricPlane">
      <DoubleVectorProperty name="MinimumU" command="SetMinimumU" number_of_elements="1" default_values="0"/>
      <DoubleVectorProperty name="MaximumU" command="SetMaximumU" number_of_elements="1" default_values="1"/>
      <DoubleVectorProperty name="MinimumV" command="SetMinimumV" number_of_elements="1" default_values="0"/>
      <DoubleVectorProperty name="MaximumV" command="SetMaximumV" number_of_elements="1" default_values="1"/>
    </Proxy>
    <Proxy name="NURBS" label="NURBS surface" class="vtkParametricNURBSSurface">
      <IntVectorProperty name="Shape" command="SetPreset" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Free-form bicubic patch"/>
          <Entry value="1" text="Sphere (rational)"/>
          <Entry value="2" text="Torus (rational)"/>
          <Entry value="3" text="Cylinder (rational)"/>
          <Entry value="4" text="Surface of revolution (vase)"/>
        </EnumerationDomain>
        <Documentation>A NURBS preset. Other NURBS surfaces come from trimmed-NURBS .vtm files
        (open the file and apply the triangulator to it).</Documentation>
      </IntVectorProperty>
    </Proxy>
    <Proxy name="Boy" label="Boy's surface" class="vtkParametricBoy">
      <DoubleVectorProperty name="Z Scale"
                            command="SetZScale"
                            number_of_elements="1"
                            default_values="0.125">
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="ConicSpiral" label="Conic spiral" class="vtkParametricConicSpiral">
      <DoubleVectorProperty name="TubeRadius"
                            command="SetA"
                            animateable="1"
                            number_of_elements="1"
                            default_values="0.2">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Height"
                            command="SetB"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Radius"
                            command="SetC"
                            number_of_elements="1"
                            default_values="0.1">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NumberOfWindings"
                            command="SetN"
                            number_of_elements="1"
                            default_values="2">
         <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="CrossCap" label="Cross-cap" class="vtkParametricCrossCap">
    </Proxy>
    <Proxy name="Dini" label="Dini's surface" class="vtkParametricDini">
      <DoubleVectorProperty name="A"
                            command="SetA"
                            animateable="1"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="B"
                            command="SetB"
                            number_of_elements="1"
                            default_values="0.2">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="Ellipsoid" label="Ellipsoid" class="vtkParametricEllipsoid">
      <DoubleVectorProperty name="X Radius"
                            command="SetXRadius"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Y Radius"
                            command="SetYRadius"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Z Radius"
                            command="SetZRadius"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="Enneper" label="Enneper's minimal surface" class="vtkParametricEnneper"/>
    <Proxy name="Figure8Klein" label="Figure 8 klein bottle" class="vtkParametricFigure8Klein">
      <DoubleVectorProperty name="Radius"
                            command="SetRadius"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="Klein" label="Klein bottle" class="vtkParametricKlein">
    </Proxy>
    <Proxy name="Mobius" label="Mobius strip" class="vtkParametricMobius">
      <DoubleVectorProperty name="Radius"
                            command="SetRadius"
                            number_of_elements="1"
                            default_values="1">
         <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumV"
                            command="SetMinimumV"
                            number_of_elements="1"
                            default_values="-1">
         <DoubleRangeDomain name="range" min="-1" max="1" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumV"
                            command="SetMaximumV"
                            number_of_elements="1"
                            default_values="1">
         <DoubleRangeDomain name="range" min="-1"  max="1" />
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="RandomHills" label="Random Hills" class="vtkParametricRandomHills">
      <IntVectorProperty name="Number of Hills"
                            command="SetNumberOfHills"
                            number_of_elements="1"
                            default_values="30">
         <IntRangeDomain name="range" min="1" />
      </IntVectorProperty>
      <DoubleVectorProperty name="Hill X-variance"
                            command="SetHillXVariance"
                            number_of_elements="1"
                            default_values="2.5">
         <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Hill Y-variance"
                            command="SetHillYVariance"
                            number_of_elements="1"
                            default_values="2.5">
         <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Hill Amplitude"
                            command="SetHillAmplitude"
                            number_of_elements="1"
                            default_values="2">
         <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <IntVectorProperty name="Allow Random Generation"
                         command="SetAllowRandomGeneration"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <IntVectorProperty name="Random Seed"
                            command="SetRandomSeed"
                            number_of_elements="1"
                            default_values="1">
      </IntVectorProperty>
      <DoubleVectorProperty name="X-Variance Scale Factor"
                            command="SetXVarianceScaleFactor"
                            number_of_elements="1"
                            default_values="0.333333333333333">
         <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Y-Variance Scale Factor"
                            command="SetYVarianceScaleFactor"
                            number_of_elements="1"
                            default_values="0.333333333333333">
         <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Amplitude Scale Factor"
                            command="SetAmplitudeScaleFactor"
                            number_of_elements="1"
                            default_values="0.333333333333333">
         <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="Roman" label="Roman surface" class="vtkParametricRoman">
      <DoubleVectorProperty name="Radius"
                            command="SetRadius"
                            number_of_elements="1"
                            default_values="1">
         <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="SuperEllipsoid" label="Super Ellipsoid" class="vtkParametricSuperEllipsoid">
      <DoubleVectorProperty name="X Radius"
                            command="SetXRadius"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Y Radius"
                            command="SetYRadius"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Z Radius"
                            command="SetZRadius"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="N1"
                            command="SetN1"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="N2"
                            command="SetN2"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="SuperToroid" label="Super Toroid" class="vtkParametricSuperToroid">
      <DoubleVectorProperty name="Ring Radius"
                            command="SetRingRadius"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Cross-section Radius"
                            command="SetCrossSectionRadius"
                            number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="X Radius"
                            command="SetXRadius"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Y Radius"
                            command="SetYRadius"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Z Radius"
                            command="SetZRadius"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="N1"
                            command="SetN1"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="N2"
                            command="SetN2"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="Torus" label="Torus" class="vtkParametricTorus">
      <DoubleVectorProperty name="Ring Radius"
                            command="SetRingRadius"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Cross-section Radius"
                            command="SetCrossSectionRadius"
                            number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
    </Proxy>
    <!-- More Parametric Surfaces-->
    <Proxy name="BohemianDome" label="Bohemian Dome" class="vtkParametricBohemianDome">
      <DoubleVectorProperty name="A"
                            command="SetA"
                            animateable="1"
                            number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="B"
                            command="SetB"
                            number_of_elements="1"
                            default_values="1.5">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
      <DoubleVectorProperty name="C"
                            command="SetC"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range" min="0" />
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="Bour" label="Bour's minimal surface" class="vtkParametricBour">
      <DoubleVectorProperty name="MinimumU"
                            command="SetMinimumU"
                            number_of_elements="1"
                            default_values="0.0">
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumU"
                            command="SetMaximumU"
                            number_of_elements="1"
                            default_values="1.0">
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumV"
                            command="SetMinimumV"
                            number_of_elements="1"
                            default_values="0.0">
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumV"
                            command="SetMaximumV"
                            number_of_elements="1"
                            default_values="12.5663706144">
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="CatalanMinimal" label="Catalan's minimal surface" class="vtkParametricCatalanMinimal">
      <DoubleVectorProperty name="MinimumU"
                            command="SetMinimumU"
                            number_of_elements="1"
                            default_values="-12.5663706144">
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumU"
                            command="SetMaximumU"
                            number_of_elements="1"
                            default_values="12.5663706144">
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumV"
                            command="SetMinimumV"
                            number_of_elements="1"
                            default_values="-1.5">
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumV"
                            command="SetMaximumV"
                            number_of_elements="1"
                            default_values="1.5">
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="Henneberg" label="Henneberg's minimal surface" class="vtkParametricHenneberg">
      <DoubleVectorProperty name="MinimumU"
                            command="SetMinimumU"
                            number_of_elements="1"
                            default_values="-1.0">
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumU"
                            command="SetMaximumU"
                            number_of_elements="1"
                            default_values="1.0">
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumV"
                            command="SetMinimumV"
                            number_of_elements="1"
                            default_values="-1.57079632679">
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumV"
                            command="SetMaximumV"
                            number_of_elements="1"
                            default_values="1.57079632679">
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="Kuen" label="Kuen's surface" class="vtkParametricKuen">
      <DoubleVectorProperty name="MinimumU"
                            command="SetMinimumU"
                            number_of_elements="1"
                            default_values="-9.42477796077">
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumU"
                            command="SetMaximumU"
                            number_of_elements="1"
                            default_values="9.42477796077">
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumV"
                            command="SetMinimumV"
                            number_of_elements="1"
                            default_values="0.0">
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumV"
                            command="SetMaximumV"
                            number_of_elements="1"
                            default_values="3.14159265359">
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="PluckerConoid" label="Plucker's conoid" class="vtkParametricPluckerConoid">
      <DoubleVectorProperty name="MinimumU"
                            command="SetMinimumU"
                            number_of_elements="1"
                            default_values="0.0">
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumU"
                            command="SetMaximumU"
                            number_of_elements="1"
                            default_values="3.0">
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumV"
                            command="SetMinimumV"
                            number_of_elements="1"
                            default_values="0.0">
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumV"
                            command="SetMaximumV"
                            number_of_elements="1"
                            default_values="6.28318530718">
      </DoubleVectorProperty>
    </Proxy>
    <Proxy name="Pseudosphere" label="Pseudosphere" class="vtkParametricPseudosphere">
      <DoubleVectorProperty name="MinimumU"
                            command="SetMinimumU"
                            number_of_elements="1"
                            default_values="-5.0">
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumU"
                            command="SetMaximumU"
                            number_of_elements="1"
                            default_values="5.0">
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumV"
                            command="SetMinimumV"
                            number_of_elements="1"
                            default_values="-3.14159265359">
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumV"
                            command="SetMaximumV"
                            number_of_elements="1"
                            default_values="3.14159265359">
      </DoubleVectorProperty>
    </Proxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="TrimmedSurfaceTriangulator" class="vtkTrimmedSurfaceTriangulator"
                 label="Trimmed Surface Triangulator">
      <Documentation short_help="Triangulate a trimmed parametric surface on a uniform lattice."
                     long_help="Cuts the (u,v) domain of a parametric surface into a uniform lattice, keeps the part inside the input trimming loops (even-odd rule), triangulates it and maps it through the surface.">
        The input's polylines and polygons are the trimming loops, with (x, y) = (u, v)
        (or normalised [0,1] coordinates). Cells wholly inside the region become two
        triangles; cells cut by the loops become the polygons cell ∩ region, triangulated.
        Output arrays: Normals and TCoords (point data); UV (point data) and LatticeCell (cell
        data) when GenerateParametricCoordinates and GenerateLatticeCells are on.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
          <DataType value="vtkMultiBlockDataSet"/>
        </DataTypeDomain>
        <Documentation>Trimming loops: polylines or polygons with (x, y) = (u, v); or a trimmed
        NURBS .vtm (blocks Surface, Trims, TrimCurves), whose surface replaces the Parametric
        Function.</Documentation>
      </InputProperty>
      <ProxyProperty name="ParametricFunction" command="SetParametricFunction"
                     label="Parametric Function">
        <ProxyListDomain name="proxy_list">
          <Proxy group="lattice_parametric_functions" name="Torus" />
          <Proxy group="lattice_parametric_functions" name="Plane" />
          <Proxy group="lattice_parametric_functions" name="NURBS" />
          <Proxy group="lattice_parametric_functions" name="Ellipsoid" />
          <Proxy group="lattice_parametric_functions" name="Boy" />
          <Proxy group="lattice_parametric_functions" name="Klein" />
          <Proxy group="lattice_parametric_functions" name="Mobius" />
          <Proxy group="lattice_parametric_functions" name="ConicSpiral" />
          <Proxy group="lattice_parametric_functions" name="CrossCap" />
          <Proxy group="lattice_parametric_functions" name="Dini" />
          <Proxy group="lattice_parametric_functions" name="Enneper" />
          <Proxy group="lattice_parametric_functions" name="Figure8Klein" />
          <Proxy group="lattice_parametric_functions" name="RandomHills" />
          <Proxy group="lattice_parametric_functions" name="Roman" />
          <Proxy group="lattice_parametric_functions" name="SuperEllipsoid" />
          <Proxy group="lattice_parametric_functions" name="SuperToroid" />
          <Proxy group="lattice_parametric_functions" name="BohemianDome" />
          <Proxy group="lattice_parametric_functions" name="Bour" />
          <Proxy group="lattice_parametric_functions" name="CatalanMinimal" />
          <Proxy group="lattice_parametric_functions" name="Henneberg" />
          <Proxy group="lattice_parametric_functions" name="Kuen" />
          <Proxy group="lattice_parametric_functions" name="PluckerConoid" />
          <Proxy group="lattice_parametric_functions" name="Pseudosphere" />
        </ProxyListDomain>
        <Documentation>The surface S(u,v).</Documentation>
      </ProxyProperty>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="2"
                         default_values="64 64">
        <IntRangeDomain name="range" min="1 1"/>
        <Documentation>Number of lattice cells along u and v (when neither ChordalTolerance nor
        MaximumEdgeLength is set).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ChordalTolerance" command="SetChordalTolerance"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>When above 0: the lattice is chosen so that the mesh stays within this
        distance of the surface (Resolution is then ignored).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumEdgeLength" command="SetMaximumEdgeLength"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>When above 0: the lattice is chosen so that no triangle edge is longer than
        this in 3D (with ChordalTolerance, the stricter wins).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RelativeTolerance" command="SetRelativeTolerance"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>CAD models: the chordal tolerance as a fraction of the model's bounding-box
        diagonal (0 = off; a model with no accuracy limit at all is meshed at 1e-3). Changing it
        re-meshes without re-reading the file.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SharedPoints" command="SetSharedPoints"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>CAD models: one point per location (a closed solid has no boundary edge),
        for export. Off: each face keeps its own copies of its edge points, at bitwise-equal
        positions, with its own normals (crisp shading).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GenerateFeatureEdges" command="SetGenerateFeatureEdges"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>CAD models: also output the B-rep edges as lines (cell data EdgeId).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumResolution" command="SetMaximumResolution"
                         number_of_elements="1" default_values="16384" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1048576"/>
        <Documentation>Most lattice cells per direction the accuracy limits may ask for.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ResolutionUsed" command="GetResolutionUsed" information_only="1"
                         number_of_elements="2" default_values="0 0">
        <SimpleIntInformationHelper/>
      </IntVectorProperty>
      <IntVectorProperty name="GenerateChordalDeviation" command="SetGenerateChordalDeviation"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Add the cell array ChordalDeviation: each triangle's sampled distance to
        the surface.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TrimCoordinates" command="SetTrimCoordinates"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Parametric (u, v)"/>
          <Entry value="1" text="Normalized [0,1]"/>
        </EnumerationDomain>
        <Documentation>How the loop coordinates are read: as (u, v), or as [0,1] x [0,1]
        mapped onto the domain.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LoopTolerance" command="SetLoopTolerance" number_of_elements="1"
                            default_values="1e-10" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.001"/>
        <Documentation>Loop points closer than this fraction of the domain diagonal are merged;
        nearly closed loops are closed.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NodeSnapFraction" command="SetNodeSnapFraction"
                            number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.45"/>
        <Documentation>Lattice nodes closer than this fraction of a cell edge to a trim point on
        that edge are moved onto it, against slivers (0 turns it off).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CutCellMinimumAngle" command="SetCutCellMinimumAngle"
                            number_of_elements="1" default_values="20">
        <DoubleRangeDomain name="range" min="0" max="30"/>
        <Documentation>Cut cells are refined with Steiner points (constrained Delaunay) until
        every triangle's smallest angle reaches this many degrees where the cell allows it;
        0 turns refinement off (ear clipping and flips).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CutCellPointsPerVertex" command="SetCutCellPointsPerVertex"
                            number_of_elements="1" default_values="4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>At most this many Steiner points per vertex of a cut cell's polygons
        (plus 8) are added by refinement.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseFunctionDomain" command="SetUseFunctionDomain"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Use the surface's own (u,v) range; when off, Domain is used.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Domain" command="SetDomain" number_of_elements="4"
                            default_values="0 1 0 1">
        <Documentation>The (u,v) domain u0 u1 v0 v1 when UseFunctionDomain is off.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="UseFunctionDomain" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="GenerateNormals" command="SetGenerateNormals"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <IntVectorProperty name="GenerateTextureCoordinates" command="SetGenerateTextureCoordinates"
                         number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <IntVectorProperty name="GenerateParametricCoordinates"
                         command="SetGenerateParametricCoordinates"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Add the point array UV: each point's raw (u,v).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GenerateLatticeCells" command="SetGenerateLatticeCells"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Add the cell array LatticeCell: the lattice cell j * NU + i of each
        triangle.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GenerateMinimumAngle" command="SetGenerateMinimumAngle"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Add the cell array MinimumAngle (degrees).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputPointsPrecision" command="SetOutputPointsPrecision"
                         number_of_elements="1" default_values="2" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Single"/>
          <Entry value="1" text="Double"/>
          <Entry value="2" text="Default (double)"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Threads of the parallel stages, through VTK's SMP tools (0 = all cores;
        1 = serial). The mesh does not depend on it.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Lattice Triangulation"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
