<ServerManagerConfiguration>
  <!-- Each proxy maps one vtkCSG class; the algorithms report progress with UpdateProgress.
       ParaView 5.11's client-server wrapper skips SetSeed(vtkTypeUInt64): the paper scene's
       Seed goes through SetSeedAsIdType.
       The vtkCSGTree inputs have no DataTypeDomain: ParaView's domains know only VTK's own
       data types; the pipeline rejects other inputs. Proxies whose output is a vtkCSGTree
       hint the render view to show it with CSGTreeRepresentation, the GPU ray tracer. -->
  <ProxyGroup name="sources">
    <SourceProxy name="CSGSceneReader" class="vtkCSGTreeReader" label="CSG Scene Reader">
      <Documentation short_help="Reads a CSG tree (.csg.json, OpenSCAD .csg or .scad)."
                     long_help="Reads a CSG tree of primitives from a scene file.">
        The format follows the extension: .csg.json (vtkCSG's scene format), .csg, the CSG
        tree OpenSCAD exports (its $fn, $fa and $fs are kept for CSG To Mesh), or .scad, an
        OpenSCAD program, evaluated into that tree by the installed openscad. The output is a
        vtkCSGTree; CSG To Mesh turns it into its exact boundary mesh.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The scene file (.csg.json, .csg or .scad).</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="csg.json csg scad" file_description="vtkCSG Scene Files"/>
        <Representation view="RenderView" type="CSGTreeRepresentation"/>
        <ShowInMenu category="vtkCSG"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="CSGPaperScene" class="vtkCSGTreeSource" label="CSG Paper Scene">
      <Documentation short_help="City, Cheese or Satellites CSG tree."
                     long_help="The procedural scenes of the CSG tree layout paper.">
        The test scenes of Ulyanov, Bogolepov and Turlapov, deterministic for a given Size and
        Seed: City (buildings of boxes and cylinders with windows subtracted; Size is the
        primitive budget), Cheese (a bevelled block minus Size spheres) and Satellites (a planet
        and Size satellites of 5 primitives on orbits, at orbit time Time).
      </Documentation>
      <IntVectorProperty name="Scene" command="SetScene" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="City"/>
          <Entry value="1" text="Cheese"/>
          <Entry value="2" text="Satellites"/>
        </EnumerationDomain>
        <Documentation>Which scene.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Size" command="SetSize" number_of_elements="1" default_values="1000">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>City primitives, cheese holes or satellites.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Time" command="SetTime" number_of_elements="1" default_values="0">
        <Documentation>Orbit time of the satellites; the other scenes ignore it.</Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="Seed" command="SetSeedAsIdType" number_of_elements="1"
                            default_values="1">
        <Documentation>Seed of the generator (non-negative): another seed, another scene.</Documentation>
      </IdTypeVectorProperty>
      <Hints>
        <Representation view="RenderView" type="CSGTreeRepresentation"/>
        <ShowInMenu category="vtkCSG"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="NaryBoolean" class="vtkNaryBooleanPolyDataFilter" label="Nary Boolean">
      <Documentation short_help="Boolean function of any number of closed meshes (QuickCSG)."
                     long_help="Computes a boolean function of N closed polygonal meshes in one pass.">
        Computes f(input 0, ..., input N-1) for the boolean function f given by Expression, over
        the 0-based indices of the inputs in the order they were selected. Each input must be a
        closed, consistently oriented 2-manifold. The output cell data InputIndex, InputCellId and
        Flipped give each facet's provenance; the field data holds the kernel's figures.
      </Documentation>
      <InputProperty name="Input" command="AddInputConnection" clean_command="RemoveAllInputs"
                     multiple_input="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The closed meshes, input 0 first.</Documentation>
      </InputProperty>
      <StringVectorProperty name="Expression" command="SetExpression" number_of_elements="1"
                            default_values="union">
        <Documentation>
          The boolean function over the inputs. Grammar: 0-based input indices; the operators
          | (union), &amp; (intersection), - (difference), ^ (exclusive or) and ~ (complement);
          parentheses; ranges a..b inside union(...), intersection(...), xor(...) and
          atleast(k, ...); and the shorthands union, intersection, xor and minK (inside at least
          K inputs) over all inputs. Examples: "0 - 1", "(0 | 1) &amp; ~2",
          "union(0..24) - union(25..49)", "min2".
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Worker threads (0: all hardware threads); the output does not depend on it.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Volumetric" command="SetVolumetric" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          The boolean on OpenVDB level sets instead, for inputs the exact kernel refuses (open,
          self-intersecting): approximate, its voxel and error estimate in the field data.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="VoxelSize" command="SetVoxelSize" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The voxel of the volumetric boolean in world units (0: the inputs' box diagonal / 256).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Volumetric"
                                   value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="LeafSize" command="SetLeafSize" number_of_elements="1"
                         default_values="20" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>KD cells with at most this many facets are solved by brute force.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputTriangles" command="SetOutputTriangles" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Triangulate the output facets; off keeps convex facets as polygons.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Expression">
        <Property name="Expression"/>
      </PropertyGroup>
      <PropertyGroup label="Kernel">
        <Property name="Volumetric"/>
        <Property name="VoxelSize"/>
        <Property name="LeafSize"/>
        <Property name="NumberOfThreads"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="vtkCSG"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="CSGTreeOptimizer" class="vtkCSGTreeOptimizer" label="CSG Tree Optimizer">
      <Documentation short_help="Restructures a CSG tree for fast ray traversal."
                     long_help="Restructures a CSG tree for fast single-hit ray traversal.">
        The phases of Ulyanov, Bogolepov and Turlapov: positive form (complements pushed to the
        leaves), spatial optimization (SAH treelets), height minimisation, and back to the
        general form. The result is exact: point membership and primitive ids are unchanged.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <Documentation>The CSG tree.</Documentation>
      </InputProperty>
      <IntVectorProperty name="PositiveForm" command="SetPositiveForm" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Push complements to the leaves first (and restore the general form last).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SpatialOptimization" command="SetSpatialOptimization"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Rebuild each treelet of one operation as a binned SAH BVH over its leaves.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="HeightMinimization" command="SetHeightMinimization"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Lower the tree by rotations and local distributions.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SAHBins" command="SetSAHBins" number_of_elements="1"
                         default_values="16" panel_visibility="advanced">
        <IntRangeDomain name="range" min="2" max="1024"/>
        <Documentation>Bins of the SAH build.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaxDuplicatedLeavesPerLeaf" command="SetMaxDuplicatedLeavesPerLeaf"
                            number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Leaves that local distributions may copy, per input leaf.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <Representation view="RenderView" type="CSGTreeRepresentation"/>
        <ShowInMenu category="vtkCSG"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="CSGToMesh" class="vtkCSGTreeToPolyData" label="CSG To Mesh">
      <Documentation short_help="The exact boundary mesh of a CSG tree."
                     long_help="Tessellates the primitives of a CSG tree and evaluates it with n-ary booleans.">
        Each primitive becomes a closed polyhedron and the tree becomes n-ary booleans over those
        meshes, evaluated bottom-up with the grouping factor G. Output cell data PrimitiveId and
        FaceId are the ray tracer's ids of the face each facet lies on.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <Documentation>The CSG tree.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="1"
                         default_values="32">
        <IntRangeDomain name="range" min="3" max="4096"/>
        <Documentation>Segments of a full circle when Chord Tolerance is 0.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ChordTolerance" command="SetChordTolerance" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Largest distance from a chord to its arc, in world units (0: use Resolution).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseOpenSCADFacets" command="SetUseOpenSCADFacets" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Tessellate with OpenSCAD's $fn/$fa/$fs where the tree carries them.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GroupingFactor" command="SetGroupingFactor" number_of_elements="1"
                         default_values="8">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          A subtree is computed once it holds G meshes or more: 2 is binary evaluation, 0 means
          infinity (the whole tree as one n-ary function). Where a boolean refuses a rounded
          intermediate result, the whole tree is computed again as one n-ary function.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Worker threads of the booleans (0: all); the output does not depend on it.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="vtkCSG"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="CSGPointClassifier" class="vtkCSGPointClassifier" label="CSG Crop Points">
      <Documentation short_help="The points of a point set inside a CSG tree or a closed mesh."
                     long_help="Keeps the points inside (or outside) a solid: a CSG tree, or a closed surface decided by its exact winding number.">
        The tree's primitives decide, the tree pruned per block of nearby points; a closed,
        consistently oriented surface is decided by the boolean kernel's exact winding number.
        Points with a NaN coordinate are skipped. Field data: PointsInside, PointsOutside,
        PointsSkipped, Seconds.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Documentation>The points.</Documentation>
      </InputProperty>
      <InputProperty name="Solid" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <Documentation>The solid: a CSG tree or a closed surface.</Documentation>
      </InputProperty>
      <IntVectorProperty name="ExtractPoints" command="SetExtractPoints" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Only the points on one side; off: every point with an Inside array.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="InsideOut" command="SetInsideOut" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Keep the points outside instead.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GenerateVertices" command="SetGenerateVertices" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>A vertex cell per output point, so that the cloud renders.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1"
                         default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Worker threads (0: all); the output does not depend on it.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="vtkCSG"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="CSGReferenceRender" class="vtkCSGReferenceRenderer" label="CSG Reference Render">
      <Documentation short_help="Ray traces a CSG tree on the CPU into id, depth and colour images."
                     long_help="The CPU reference of the GPU ray tracer: one ray per pixel.">
        The single-hit traversal of the CSG tree layout paper on the CPU, threaded over pixels:
        an image of Width x Height points (origin at the lower left) with the point arrays
        PrimitiveId and FaceId (-1 where the ray misses), Depth (distance from the camera),
        Normal, RGB (headlight shading) and Steps (traversal iterations). The camera has
        vtkCamera's meaning; with Reset Camera on it frames the tree as the render view's
        camera reset does. The GPU representation must match its PrimitiveId image.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <Documentation>The CSG tree.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Width" command="SetWidth" number_of_elements="1" default_values="300">
        <IntRangeDomain name="range" min="1" max="32768"/>
        <Documentation>Image width in pixels.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Height" command="SetHeight" number_of_elements="1" default_values="300">
        <IntRangeDomain name="range" min="1" max="32768"/>
        <Documentation>Image height in pixels.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Position" command="SetPosition" number_of_elements="3"
                            default_values="0 0 1">
        <Documentation>Camera position.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FocalPoint" command="SetFocalPoint" number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>Camera focal point.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ViewUp" command="SetViewUp" number_of_elements="3"
                            default_values="0 1 0">
        <Documentation>Camera view up (made orthogonal to the view direction).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ViewAngle" command="SetViewAngle" number_of_elements="1"
                            default_values="30">
        <DoubleRangeDomain name="range" min="0.00000001" max="179"/>
        <Documentation>Vertical view angle in degrees.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ResetCamera" command="SetResetCamera" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Frame the tree's bounds along the current view direction first.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Background" command="SetBackground" number_of_elements="3"
                            default_values="0 0 0">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>RGB of the pixels that miss.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Image">
        <Property name="Width"/>
        <Property name="Height"/>
        <Property name="Background"/>
      </PropertyGroup>
      <PropertyGroup label="Camera">
        <Property name="Position"/>
        <Property name="FocalPoint"/>
        <Property name="ViewUp"/>
        <Property name="ViewAngle"/>
        <Property name="ResetCamera"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="vtkCSG"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="representations">
    <RepresentationProxy name="CSGTreeRepresentation" class="vtkCSGTreeRepresentation"
                         processes="client|renderserver|dataserver">
      <Documentation short_help="Shows a CSG tree in the render view by GPU ray tracing.">
        Each pixel traces its camera ray through the CSG tree (vtkOpenGLCSGMapper) and writes
        the hit's depth, so the tree and polygonal data occlude each other and ranks composite.
        The tree is drawn where the pipeline produced it, so this representation always renders
        on the server. Surface cell selections report primitives: cell id = primitive id (once
        vtkOpenGLCSGMapper draws in the hardware selector's passes).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <Documentation>The CSG tree.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Visibility" command="SetVisibility" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Show the tree.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DiffuseColor" command="SetDiffuseColor" number_of_elements="3"
                            default_values="1 1 1">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>Colour of the primitives that carry none.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Ambient" command="SetAmbient" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Ambient coefficient of the Phong lighting.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Diffuse" command="SetDiffuse" number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Diffuse coefficient of the Phong lighting.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Specular" command="SetSpecular" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Specular coefficient of the Phong lighting.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SpecularPower" command="SetSpecularPower" number_of_elements="1"
                            default_values="100">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Specular exponent.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SpecularColor" command="SetSpecularColor" number_of_elements="3"
                            default_values="1 1 1">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>Colour of the highlights.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Position" command="SetPosition" number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>Translation of the tree.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Orientation" command="SetOrientation" number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>Rotation of the tree about x, y and z, in degrees.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Scale" command="SetScale" number_of_elements="3"
                            default_values="1 1 1">
        <Documentation>Scale of the tree along x, y and z.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Pickable" command="SetPickable" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Whether selections see the tree.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxTreeHeight" command="SetMaxTreeHeight" number_of_elements="1"
                         default_values="64" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="4096"/>
        <Documentation>
          Highest tree the traversal stacks are built for; a higher tree is not drawn
          (optimize it with CSG Tree Optimizer, or raise this).
        </Documentation>
      </IntVectorProperty>
    </RepresentationProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
