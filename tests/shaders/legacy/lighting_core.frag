#version 330 core
// lighting.frag written by hand in GLSL 3.30: its twin, the fixed-function state as uniforms.
struct Light { vec4 ambient; vec4 diffuse; vec4 specular; vec4 position; vec4 halfVector; };
struct Material { vec4 emission; vec4 ambient; vec4 diffuse; vec4 specular; float shininess; };
uniform Light u_light;
uniform Material u_material;
uniform vec4 u_model_ambient;
in vec3 normal;
out vec4 fragColor;

void main()
{
    vec3 n = normalize(normal);
    vec3 lightDir = normalize(vec3(u_light.position));
    float NdotL = max(dot(n, lightDir), 0.0);
    vec4 diffuse = u_material.diffuse * u_light.diffuse;
    vec4 ambient = u_material.ambient * u_light.ambient;
    vec4 globalAmbient = u_model_ambient * u_material.ambient;
    vec4 color = u_material.emission + globalAmbient + ambient + NdotL * diffuse;
    if (NdotL > 0.0) {
        float NdotHV = max(dot(n, normalize(u_light.halfVector.xyz)), 0.0);
        color += u_material.specular * u_light.specular * pow(NdotHV, u_material.shininess);
    }
    fragColor = color;
}
