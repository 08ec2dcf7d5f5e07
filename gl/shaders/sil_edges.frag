#version 330 core
// Explicit edges: r = silhouette or border, g = crease, b = material boundary, a = intersection;
// blended additively into RGBA8, which saturates at 1 (a logical OR of the quads covering the
// pixel).
flat in vec4 f_class;
layout(location = 0) out vec4 o_class;

void main() { o_class = f_class; }
