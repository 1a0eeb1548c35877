#version 120
// diffuse from light 0, the surface's colour kept in the material's ambient
varying vec3 normal;
void main()
{
    vec3 N = normalize(normal);
    vec3 L = normalize(gl_LightSource[0].position.xyz);
    float k = max(dot(N, L), 0.0);
    gl_FragColor = vec4(k * gl_LightSource[0].diffuse.rgb * gl_FrontMaterial.ambient.rgb, 1.0);
}
