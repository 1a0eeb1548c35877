uniform sampler2D BumpTex; //The bump-map
varying vec4 passcolor; //Receiving the vertex color from the vertex shader
varying vec3 LightDir; //Receiving the transformed light direction

void main()
{
    //Get the norm of the bump-map from BumpTex by using texture2D()and gl_TexCoord[0].xy
    vec3 BumpNorm = vec3(texture2D(BumpTex, gl_TexCoord[0].xy));
    //Expand the bump-map into a normalized signed vector (actually in a ranges of [-1,1])
    BumpNorm = (BumpNorm -0.5) * 2.0;

    vec3 lVec = normalize(LightDir);
    float diffuse = max( dot(lVec, BumpNorm), 0.0 );

    gl_FragColor = vec4(diffuse*passcolor.rgb, passcolor.w);
}
