<ServerManagerConfiguration>
  <!-- The CAD reader (LatticeTriangulation::IOCAD): added to the plugin only when the module is
       built (OpenCASCADE found, LT_WITH_CAD on). -->
  <ProxyGroup name="sources">
    <SourceProxy name="CADReader" label="CAD model reader (OCCT)" class="vtkCADReader">
      <Documentation short_help="Reads STEP, IGES and BREP files as a B-rep model."
                     long_help="Reads a CAD model through Open CASCADE into the B-rep model multiblock (faces as trimmed analytic or NURBS surfaces sharing edges).">
        STEP and IGES files are read with names, colours and assemblies; the faces and shells
        that fail the conversion's checks are healed (ShapeFix) when Heal is on; the shape is
        converted (planes, cylinders, cones, spheres and tori stay analytic, other surfaces
        become NURBS) and written as blocks Vertices, Edges and Faces (docs/model-format.md).
        Faces that cannot be converted are left out with a warning.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" animateable="0"
                            number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The CAD file (.step, .stp, .iges, .igs, .brep).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Heal" command="SetHeal" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Heal with OCCT's ShapeFix the faces and shells that fail the checks
          the conversion relies on (an edge without a curve or shorter than its tolerance,
          edges that do not chain, (u,v) curves that do not meet, a face of a shell turned
          over). OCCT's translators do not heal the whole shape themselves, so with Heal off
          nothing is healed.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="HealWholeShape" command="SetHealWholeShape" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>With Heal on, heal the whole shape with ShapeFix_Shape instead (slower
          than reading most files).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DetailedWarnings" command="SetDetailedWarnings"
                         number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Warn about each of the file's tolerance facts (an edge whose faces
          disagree beyond its tolerance, an approximated surface or curve), not only one line
          per kind with how many and the worst.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="HealingFixes" command="GetHealingFixes" information_only="1"
                         number_of_elements="1" default_values="0">
        <SimpleIntInformationHelper/>
        <Documentation>How many faces and shells the healing fixed (with HealWholeShape:
          how many fixes ShapeFix_Shape made).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="step stp iges igs brep STEP STP IGES IGS BREP"
                       file_description="CAD model (OCCT)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
