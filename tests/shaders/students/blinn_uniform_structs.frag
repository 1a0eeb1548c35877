#version 330 core
// A correct Blinn-Phong reading its light and material from uniform structs.
struct Light { vec3 position; vec3 color; };
struct Material { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; };
in vec3 fragNormal;
in vec3 fragPos;
uniform Light light;
uniform Material material;
uniform vec3 viewPos;
out vec4 FragColor;
void main() {
    vec3 norm = normalize(fragNormal);
    vec3 lightDir = normalize(light.position - fragPos);
    vec3 viewDir = normalize(viewPos - fragPos);
    vec3 halfwayDir = normalize(lightDir + viewDir);
    float diff = max(dot(norm, lightDir), 0.0);
    float specAngle = max(dot(norm, halfwayDir), 0.0);
    vec3 ambient = material.ambient * material.diffuse;
    vec3 diffuse = diff * light.color * material.diffuse;
    float spec = diff > 0.0 ? pow(specAngle, material.shininess) : 0.0;
    vec3 specular = spec * light.color * material.specular;
    FragColor = vec4(ambient + diffuse + specular, 1.0);
}
