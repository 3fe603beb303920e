// ESSL 1.00 prelude: the names the shared sources (this folder) use for stage I/O;
// shaders_gl3/prelude.glsl maps the same names for GLSL 330.
#ifdef GLIM_VERTEX
#define GLIM_ATTRIBUTE attribute
#define GLIM_VARYING varying
#else
#define GLIM_VARYING varying
#define GLIM_FRAG_COLOR gl_FragColor
#endif
#define GLIM_TEX2D texture2D
