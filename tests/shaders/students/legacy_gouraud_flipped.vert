#version 120
// A GLSL 1.x Gouraud vertex stage in its own names, its view direction flipped: GL 2.1's light, material and matrices.
varying vec3 shade;

void main() {
    vec4 eye = gl_ModelViewMatrix * gl_Vertex;
    vec3 N = normalize(gl_NormalMatrix * gl_Normal);
    vec3 L = normalize(gl_LightSource[0].position.xyz - eye.xyz);
    vec3 V = normalize(eye.xyz);
    vec3 H = normalize(L + V);
    float nl = max(dot(N, L), 0.0);
    float nh = max(dot(N, H), 0.0);
    float sp = nl > 0.0 ? pow(nh, gl_FrontMaterial.shininess) : 0.0;
    vec3 amb = gl_LightModel.ambient.rgb * gl_FrontMaterial.diffuse.rgb;
    vec3 dif = nl * gl_LightSource[0].diffuse.rgb * gl_FrontMaterial.diffuse.rgb;
    vec3 spc = sp * gl_LightSource[0].diffuse.rgb * gl_FrontMaterial.specular.rgb;
    shade = amb + dif + spc;
    gl_Position = ftransform();
}
