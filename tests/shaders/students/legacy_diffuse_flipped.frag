#version 120
// diffuse light, the light's position taken for the way its rays travel
varying vec3 normal;

void main()
{
    vec3 N = normalize(normal);
    vec3 L = normalize(-gl_LightSource[0].position.xyz);
    float lambert = max(dot(N, L), 0.0);
    vec3 col = lambert * gl_LightSource[0].diffuse.rgb * gl_FrontMaterial.diffuse.rgb;
    gl_FragColor = vec4(col, 1.0);
}
