#version 330 core
// a student's Phong shading, the vertex stage: the normal handed on as the mesh gives it

in vec3 vertexPos;
in vec3 vertexNormal;

uniform mat4 uModel;
uniform mat4 uView;
uniform mat4 uProj;
uniform mat3 uNormalMatrix;

out vec3 fragPos;
out vec3 fragNormal;

void main()
{
    vec4 world = uModel * vec4(vertexPos, 1.0);
    vec4 eye = uView * world;
    fragPos = eye.xyz;
    fragNormal = vertexNormal;
    gl_Position = uProj * eye;
}
