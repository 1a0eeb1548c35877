#version 120
// Per-pixel lighting from the handout's "Colour in Shaders" slides: ambient
// (global and the light's), diffuse with max(L.N, 0), specular with (N.H)^shininess.
varying vec3 normal;

void main()
{
    vec3 n = normalize(normal);
    vec3 lightDir = normalize(vec3(gl_LightSource[0].position));
    float NdotL = max(dot(n, lightDir), 0.0);
    vec4 diffuse = gl_FrontMaterial.diffuse * gl_LightSource[0].diffuse;
    vec4 ambient = gl_FrontMaterial.ambient * gl_LightSource[0].ambient;
    vec4 globalAmbient = gl_LightModel.ambient * gl_FrontMaterial.ambient;
    vec4 color = gl_FrontMaterial.emission + globalAmbient + ambient + NdotL * diffuse;
    if (NdotL > 0.0) {
        float NdotHV = max(dot(n, normalize(gl_LightSource[0].halfVector.xyz)), 0.0);
        color += gl_FrontMaterial.specular * gl_LightSource[0].specular * pow(NdotHV, gl_FrontMaterial.shininess);
    }
    gl_FragColor = color;
}
