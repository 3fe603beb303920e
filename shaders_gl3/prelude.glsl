// GLSL 330 core prelude: maps the shared sources' macros (shaders_gles2/, written
// to ESSL 1.00) onto 330 syntax.
// Precision qualifiers in the shared code are accepted and ignored by GLSL 330.
#ifdef GLIM_VERTEX
#define GLIM_ATTRIBUTE in
#define GLIM_VARYING out
#else
#define GLIM_VARYING in
out vec4 fragColor;
#define GLIM_FRAG_COLOR fragColor
#endif
#define GLIM_TEX2D texture
// GL 3.3 compares depth textures in the sampler (sampler2DShadow, hardware 2x2
// filtering of the comparison where the driver does it).
#define GLIM_HW_SHADOW_COMPARE 1
