#version 330 core
// blend_fill_floor: the cheapest fragment a blended layer can have (a constant colour).
uniform vec4 u_color;
layout(location = 0) out vec4 o_color;
void main() { o_color = u_color; }
