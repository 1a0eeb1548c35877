// Shadertoy's Image pass: the page's uniforms (declared only where the shader reads them)
// and the entry point that calls the user's mainImage with the pixel's coordinate.
uniform vec3 iResolution;
uniform float iTime;
uniform float iTimeDelta;
uniform float iFrameRate;
uniform int iFrame;
uniform float iChannelTime[4];
uniform vec3 iChannelResolution[4];
uniform vec4 iMouse;
uniform vec4 iDate;
uniform float iSampleRate;
uniform sampler2D iChannel0;
uniform sampler2D iChannel1;
uniform sampler2D iChannel2;
uniform sampler2D iChannel3;
//main
out vec4 sdbg_fragColor;
void main() { mainImage(sdbg_fragColor, gl_FragCoord.xy); }
