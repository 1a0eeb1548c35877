varying vec4 passcolor; //The vertex color passed
varying vec3 LightDir; //The transformed light direction, to pass to the fragment shader

attribute vec3 tangent;

void main()
{
    //Put the color in a varying variable
    passcolor = gl_Color;
    //Put the vertex in the position passed
    gl_Position = ftransform();
    //Use the first set of texture coordinates in the fragment shader
    gl_TexCoord[0] = gl_MultiTexCoord0;
    // transform the normal into eye space and normalize the result */
    vec3 n = normalize(gl_NormalMatrix * gl_Normal);
    /* first transform the tangent into eye space - use gl_NormalMatrix and normalize the result */
    vec3 t = normalize(gl_NormalMatrix * tangent);
    //calculate binormal vector by ferforming cross product between normal and tangent
    vec3 b = cross(n, t);
    vec3 vVertex = vec3(gl_ModelViewMatrix * gl_Vertex);
    vec3 tmpVec = gl_LightSource[0].position.xyz - vVertex;

    LightDir.x = dot(tmpVec, t);
    LightDir.y = dot(tmpVec, b);
    LightDir.z = dot(tmpVec, n);
}
