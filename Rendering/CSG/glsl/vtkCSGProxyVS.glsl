//VTK::System::Dec
// SPDX-License-Identifier: BSD-3-Clause
// The proxy geometry whose fragments run vtkCSGTraversalFS.glsl: the back faces of the
// tree's bounding box in model coordinates (so that pixels off the tree's footprint cost
// nothing, and a camera inside the box still covers the screen), or a quad over the
// viewport in normalized device coordinates, under an identity matrix, for an unbounded
// tree. Fragments find their ray from gl_FragCoord and csgViewport.

in vec4 vertexMC;
uniform mat4 csgMCDCMatrix; // model to normalized device coordinates
out vec2 texCoord;          // unused once csgViewport is set

void main()
{
  gl_Position = csgMCDCMatrix * vertexMC;
  texCoord = vec2(0.0);
}
