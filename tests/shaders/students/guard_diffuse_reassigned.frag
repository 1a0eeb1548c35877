#version 330 core
// a student's diffuse: the cosine is computed, then set to zero in place where the surface faces away
in vec3 surfNormal;

uniform vec3 sunDirection;
uniform vec3 sunColour;
uniform vec3 paint;

out vec4 fragOut;

void main()
{
    vec3 n = normalize(surfNormal);
    vec3 l = normalize(-sunDirection);

    float lambert = dot(n, l);
    if (lambert < 0.0)
        lambert = 0.0;

    vec3 shade = lambert * sunColour * paint;
    fragOut = vec4(shade, 1.0);
}
