// GLSL 1.10 (no #version): the vertex colour, tinted and darkened towards the bottom.
uniform vec3 tint;
void main() {
    vec3 tinted = gl_Color.rgb * (tint + vec3(0.5));
    gl_FragColor = vec4(tinted * gl_TexCoord[0].t, gl_Color.a);
}
