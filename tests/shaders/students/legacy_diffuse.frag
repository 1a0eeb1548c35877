#version 120
// diffuse light the lab's way: light 0's position (w = 0) points towards the light
varying vec3 normal;

void main()
{
    vec3 N = normalize(normal);
    vec3 L = normalize(gl_LightSource[0].position.xyz);
    float lambert = max(dot(N, L), 0.0);
    vec3 col = lambert * gl_LightSource[0].diffuse.rgb * gl_FrontMaterial.diffuse.rgb;
    gl_FragColor = vec4(col, 1.0);
}
