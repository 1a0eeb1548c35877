#version 120
// Legacy per-vertex setup for per-pixel Phong lighting.

attribute vec3 aPosition;
attribute vec3 aNormal;
attribute vec2 aTexCoord;

uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;

varying vec3 vEyePos;
varying vec3 vEyeNormal;
varying vec2 vTexCoord;

void main()
{
    vec4 eye = uModelView * vec4(aPosition, 1.0);
    vEyePos = eye.xyz;
    vEyeNormal = normalize(uNormalMatrix * aNormal);
    vTexCoord = aTexCoord;
    gl_Position = uProjection * eye;
}
