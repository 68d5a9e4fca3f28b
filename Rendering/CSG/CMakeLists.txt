set(classes
  vtkCSGActor
  vtkCSGIdBuffer
  vtkCSGRenderPass
  vtkOpenGLCSGMapper)

# The shaders stay .glsl files, encoded into C strings at build time as VTK's own
# (vtk_encode_string comes with find_package(VTK)).
set(shader_sources)
set(shader_headers)
foreach (shader IN ITEMS vtkCSGMeshLeaf vtkCSGPrimitives vtkCSGProxyVS vtkCSGTraversalFS)
  vtk_encode_string(
    INPUT         "glsl/${shader}.glsl"
    HEADER_OUTPUT shader_header
    SOURCE_OUTPUT shader_source)
  list(APPEND shader_sources "${shader_source}")
  list(APPEND shader_headers "${shader_header}")
endforeach ()

vtk_module_add_module(vtkCSG::RenderingCSG
  CLASSES ${classes}
  SOURCES ${shader_sources}
  PRIVATE_HEADERS ${shader_headers})
vtk_module_link(vtkCSG::RenderingCSG
  PRIVATE
    csgRenderingKernel
    csgTreeKernel)
