// OpenGL ES 2.0 enums that <GL/glcorearb.h> lacks, and the ES 2.0 extension
// enums glim's GLES2 path uses, in one place. Most extension enums share their
// value with the desktop core name (GL_DEPTH_STENCIL_OES == GL_DEPTH_STENCIL);
// they are listed so GLES2 code can use the spelling of the extension it
// depends on. The one that differs matters: GL_HALF_FLOAT_OES (0x8D61) is the
// texel type of OES_texture_half_float, GL_HALF_FLOAT (0x140B) the desktop /
// ES 3.0 one; each is rejected where the other is expected.
#pragma once

// ES 2.0 core: unsized texture formats of the compatibility family.
#define GL_LUMINANCE 0x1909
#define GL_LUMINANCE_ALPHA 0x190A
#define GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS 0x8CD9

// OES_texture_half_float / OES_texture_half_float_linear
#define GL_HALF_FLOAT_OES 0x8D61

// OES_depth_texture, OES_depth24, OES_packed_depth_stencil
#define GL_DEPTH_COMPONENT24_OES 0x81A6
#define GL_DEPTH_STENCIL_OES 0x84F9
#define GL_UNSIGNED_INT_24_8_OES 0x84FA
#define GL_DEPTH24_STENCIL8_OES 0x88F0

// OES_rgb8_rgba8
#define GL_RGB8_OES 0x8051
#define GL_RGBA8_OES 0x8058

// EXT_color_buffer_half_float
#define GL_RGBA16F_EXT 0x881A
#define GL_RGB16F_EXT 0x881B
#define GL_R16F_EXT 0x822D
#define GL_RG16F_EXT 0x822F

// EXT_texture_rg
#define GL_RED_EXT 0x1903
#define GL_RG_EXT 0x8227

// EXT_shadow_samplers
#define GL_TEXTURE_COMPARE_MODE_EXT 0x884C
#define GL_TEXTURE_COMPARE_FUNC_EXT 0x884D
#define GL_COMPARE_REF_TO_TEXTURE_EXT 0x884E
#define GL_SAMPLER_2D_SHADOW_EXT 0x8B62

// OES_standard_derivatives
#define GL_FRAGMENT_SHADER_DERIVATIVE_HINT_OES 0x8B8B

// OES_vertex_array_object
#define GL_VERTEX_ARRAY_BINDING_OES 0x85B5

// EXT_texture_filter_anisotropic (core GL 4.6 as GL_TEXTURE_MAX_ANISOTROPY)
#define GL_TEXTURE_MAX_ANISOTROPY_EXT 0x84FE
#define GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT 0x84FF

// EXT_disjoint_timer_query (same values as ARB_timer_query)
#define GL_TIME_ELAPSED_EXT 0x88BF
#define GL_TIMESTAMP_EXT 0x8E28
#define GL_QUERY_RESULT_EXT 0x8866
#define GL_QUERY_RESULT_AVAILABLE_EXT 0x8867
#define GL_GPU_DISJOINT_EXT 0x8FBB
