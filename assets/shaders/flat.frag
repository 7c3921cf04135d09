#version 330 core
// flat.frag: flat-coloured 2D triangles: the interpolated colour
in vec4 vColour;
out vec4 fragColour;
void main() { fragColour = vColour; }
