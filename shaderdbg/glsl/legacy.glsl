// GLSL 1.10/1.20 built-ins in core 3.30 terms (used by shaderdbg/legacy); one declaration a line.
// A legacy shader's built-in gl_X becomes sdbg_gl_X; only the lines a shader needs are
// joined onto one of its own lines, so its line numbers stay its own.

// The built-in uniform state's structs (GLSL 1.20, section 7.5), fields in the spec's order.
struct sdbg_gl_LightSourceParameters { vec4 ambient; vec4 diffuse; vec4 specular; vec4 position; vec4 halfVector; vec3 spotDirection; float spotExponent; float spotCutoff; float spotCosCutoff; float constantAttenuation; float linearAttenuation; float quadraticAttenuation; };
struct sdbg_gl_MaterialParameters { vec4 emission; vec4 ambient; vec4 diffuse; vec4 specular; float shininess; };
struct sdbg_gl_LightModelParameters { vec4 ambient; };
struct sdbg_gl_LightModelProducts { vec4 sceneColor; };
struct sdbg_gl_LightProducts { vec4 ambient; vec4 diffuse; vec4 specular; };
struct sdbg_gl_FogParameters { vec4 color; float density; float start; float end; float scale; };

// The texture lookups (GLSL 1.20, section 8.7) on core texture functions. A helper keeps the
// legacy name, so a user's own variable called `texture` cannot shadow the core function,
// and a compiler message about a call names the function the user wrote. The overloads
// with a bias exist in fragment shaders only.
vec4 sdbg_texture1D(sampler1D sdbg_s, float sdbg_p) { return texture(sdbg_s, sdbg_p); }
vec4 sdbg_texture1D(sampler1D sdbg_s, float sdbg_p, float sdbg_bias) { return texture(sdbg_s, sdbg_p, sdbg_bias); }
vec4 sdbg_texture1DProj(sampler1D sdbg_s, vec2 sdbg_p) { return textureProj(sdbg_s, sdbg_p); }
vec4 sdbg_texture1DProj(sampler1D sdbg_s, vec4 sdbg_p) { return textureProj(sdbg_s, sdbg_p); }
vec4 sdbg_texture1DProj(sampler1D sdbg_s, vec2 sdbg_p, float sdbg_bias) { return textureProj(sdbg_s, sdbg_p, sdbg_bias); }
vec4 sdbg_texture1DProj(sampler1D sdbg_s, vec4 sdbg_p, float sdbg_bias) { return textureProj(sdbg_s, sdbg_p, sdbg_bias); }
vec4 sdbg_texture1DLod(sampler1D sdbg_s, float sdbg_p, float sdbg_lod) { return textureLod(sdbg_s, sdbg_p, sdbg_lod); }
vec4 sdbg_texture1DProjLod(sampler1D sdbg_s, vec2 sdbg_p, float sdbg_lod) { return textureProjLod(sdbg_s, sdbg_p, sdbg_lod); }
vec4 sdbg_texture1DProjLod(sampler1D sdbg_s, vec4 sdbg_p, float sdbg_lod) { return textureProjLod(sdbg_s, sdbg_p, sdbg_lod); }
vec4 sdbg_texture2D(sampler2D sdbg_s, vec2 sdbg_p) { return texture(sdbg_s, sdbg_p); }
vec4 sdbg_texture2D(sampler2D sdbg_s, vec2 sdbg_p, float sdbg_bias) { return texture(sdbg_s, sdbg_p, sdbg_bias); }
vec4 sdbg_texture2DProj(sampler2D sdbg_s, vec3 sdbg_p) { return textureProj(sdbg_s, sdbg_p); }
vec4 sdbg_texture2DProj(sampler2D sdbg_s, vec4 sdbg_p) { return textureProj(sdbg_s, sdbg_p); }
vec4 sdbg_texture2DProj(sampler2D sdbg_s, vec3 sdbg_p, float sdbg_bias) { return textureProj(sdbg_s, sdbg_p, sdbg_bias); }
vec4 sdbg_texture2DProj(sampler2D sdbg_s, vec4 sdbg_p, float sdbg_bias) { return textureProj(sdbg_s, sdbg_p, sdbg_bias); }
vec4 sdbg_texture2DLod(sampler2D sdbg_s, vec2 sdbg_p, float sdbg_lod) { return textureLod(sdbg_s, sdbg_p, sdbg_lod); }
vec4 sdbg_texture2DProjLod(sampler2D sdbg_s, vec3 sdbg_p, float sdbg_lod) { return textureProjLod(sdbg_s, sdbg_p, sdbg_lod); }
vec4 sdbg_texture2DProjLod(sampler2D sdbg_s, vec4 sdbg_p, float sdbg_lod) { return textureProjLod(sdbg_s, sdbg_p, sdbg_lod); }
vec4 sdbg_texture3D(sampler3D sdbg_s, vec3 sdbg_p) { return texture(sdbg_s, sdbg_p); }
vec4 sdbg_texture3D(sampler3D sdbg_s, vec3 sdbg_p, float sdbg_bias) { return texture(sdbg_s, sdbg_p, sdbg_bias); }
vec4 sdbg_texture3DProj(sampler3D sdbg_s, vec4 sdbg_p) { return textureProj(sdbg_s, sdbg_p); }
vec4 sdbg_texture3DProj(sampler3D sdbg_s, vec4 sdbg_p, float sdbg_bias) { return textureProj(sdbg_s, sdbg_p, sdbg_bias); }
vec4 sdbg_texture3DLod(sampler3D sdbg_s, vec3 sdbg_p, float sdbg_lod) { return textureLod(sdbg_s, sdbg_p, sdbg_lod); }
vec4 sdbg_texture3DProjLod(sampler3D sdbg_s, vec4 sdbg_p, float sdbg_lod) { return textureProjLod(sdbg_s, sdbg_p, sdbg_lod); }
vec4 sdbg_textureCube(samplerCube sdbg_s, vec3 sdbg_p) { return texture(sdbg_s, sdbg_p); }
vec4 sdbg_textureCube(samplerCube sdbg_s, vec3 sdbg_p, float sdbg_bias) { return texture(sdbg_s, sdbg_p, sdbg_bias); }
vec4 sdbg_textureCubeLod(samplerCube sdbg_s, vec3 sdbg_p, float sdbg_lod) { return textureLod(sdbg_s, sdbg_p, sdbg_lod); }

// Shadow lookups return vec4(d, d, d, 1): GL 2.1's default DEPTH_TEXTURE_MODE, LUMINANCE.
vec4 sdbg_shadow1D(sampler1DShadow sdbg_s, vec3 sdbg_p) { return vec4(vec3(texture(sdbg_s, sdbg_p)), 1.0); }
vec4 sdbg_shadow1D(sampler1DShadow sdbg_s, vec3 sdbg_p, float sdbg_bias) { return vec4(vec3(texture(sdbg_s, sdbg_p, sdbg_bias)), 1.0); }
vec4 sdbg_shadow2D(sampler2DShadow sdbg_s, vec3 sdbg_p) { return vec4(vec3(texture(sdbg_s, sdbg_p)), 1.0); }
vec4 sdbg_shadow2D(sampler2DShadow sdbg_s, vec3 sdbg_p, float sdbg_bias) { return vec4(vec3(texture(sdbg_s, sdbg_p, sdbg_bias)), 1.0); }
vec4 sdbg_shadow1DProj(sampler1DShadow sdbg_s, vec4 sdbg_p) { return vec4(vec3(textureProj(sdbg_s, sdbg_p)), 1.0); }
vec4 sdbg_shadow1DProj(sampler1DShadow sdbg_s, vec4 sdbg_p, float sdbg_bias) { return vec4(vec3(textureProj(sdbg_s, sdbg_p, sdbg_bias)), 1.0); }
vec4 sdbg_shadow2DProj(sampler2DShadow sdbg_s, vec4 sdbg_p) { return vec4(vec3(textureProj(sdbg_s, sdbg_p)), 1.0); }
vec4 sdbg_shadow2DProj(sampler2DShadow sdbg_s, vec4 sdbg_p, float sdbg_bias) { return vec4(vec3(textureProj(sdbg_s, sdbg_p, sdbg_bias)), 1.0); }
vec4 sdbg_shadow1DLod(sampler1DShadow sdbg_s, vec3 sdbg_p, float sdbg_lod) { return vec4(vec3(textureLod(sdbg_s, sdbg_p, sdbg_lod)), 1.0); }
vec4 sdbg_shadow2DLod(sampler2DShadow sdbg_s, vec3 sdbg_p, float sdbg_lod) { return vec4(vec3(textureLod(sdbg_s, sdbg_p, sdbg_lod)), 1.0); }
vec4 sdbg_shadow1DProjLod(sampler1DShadow sdbg_s, vec4 sdbg_p, float sdbg_lod) { return vec4(vec3(textureProjLod(sdbg_s, sdbg_p, sdbg_lod)), 1.0); }
vec4 sdbg_shadow2DProjLod(sampler2DShadow sdbg_s, vec4 sdbg_p, float sdbg_lod) { return vec4(vec3(textureProjLod(sdbg_s, sdbg_p, sdbg_lod)), 1.0); }
