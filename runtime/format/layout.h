// The on-disk layout of a .glim level: constants and record structs, shared by
// the reader (runtime/format) and the writer (cooker/pack). docs/format.md is
// the specification; this header must match it field for field.
//
// Every record is a plain little-endian struct with explicit padding, so the
// reader copies it with memcpy (no unaligned or aliasing reads) and a
// static_assert pins its size. glim builds only on little-endian hosts.
#pragma once

#include <cstddef>
#include <cstdint>

namespace glim::format {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, ".glim is little-endian; add byte swapping to port");

constexpr char kMagic[8] = {'G', 'L', 'I', 'M', 'L', 'V', 'L', '\0'};
constexpr uint16_t kMajorVersion = 1;
constexpr uint16_t kMinorVersion = 1;  // 1.1: ENVM (docs/format.md, changelog)
constexpr uint32_t kSectionAlignment = 16;  // every section offset and blob offset
constexpr uint32_t kNone = 0xFFFFFFFFu;     // "no index" in every u32 reference

constexpr uint32_t fourcc(char a, char b, char c, char d) {
  return static_cast<uint32_t>(static_cast<uint8_t>(a)) | static_cast<uint32_t>(static_cast<uint8_t>(b)) << 8 |
         static_cast<uint32_t>(static_cast<uint8_t>(c)) << 16 | static_cast<uint32_t>(static_cast<uint8_t>(d)) << 24;
}

enum class SectionId : uint32_t {
  Strings = fourcc('S', 'T', 'R', 'S'),
  Meta = fourcc('M', 'E', 'T', 'A'),
  Meshes = fourcc('M', 'E', 'S', 'H'),
  Primitives = fourcc('P', 'R', 'I', 'M'),
  Materials = fourcc('M', 'A', 'T', 'L'),
  Textures = fourcc('T', 'E', 'X', 'R'),
  Instances = fourcc('I', 'N', 'S', 'T'),
  LightmapPages = fourcc('L', 'M', 'A', 'P'),
  ProbeGrids = fourcc('P', 'R', 'O', 'B'),
  StaticShadow = fourcc('S', 'H', 'D', 'W'),
  Skin = fourcc('S', 'K', 'I', 'N'),
  Cameras = fourcc('C', 'A', 'M', 'R'),
  Environment = fourcc('E', 'N', 'V', 'M'),  // since 1.1
};

// ---------------------------------------------------------------------------
// File header (64 bytes at offset 0) and section table (32 bytes per entry, at
// sectionTableOffset). headerCrc covers header bytes [0, 60) and the table.
struct FileHeader {
  char magic[8];
  uint16_t major;
  uint16_t minor;
  uint8_t target;       // Target
  uint8_t reserved0;
  uint16_t flags;       // none defined in 1.0; must be 0
  uint32_t sectionCount;
  uint32_t headerSize;  // 64
  uint64_t fileSize;
  uint32_t sectionTableOffset;  // 64 in 1.0
  uint32_t reserved1[6];
  uint32_t headerCrc;
};
static_assert(sizeof(FileHeader) == 64);
constexpr size_t kHeaderCrcOffset = offsetof(FileHeader, headerCrc);

struct SectionEntry {
  uint32_t id;           // SectionId (fourcc)
  uint32_t recordSize;   // bytes per record; a newer minor may grow it, readers use the stride
  uint64_t offset;       // from file start, multiple of kSectionAlignment
  uint64_t size;         // bytes, records + blob
  uint32_t count;        // number of records
  uint32_t crc;          // CRC-32 of the section's bytes
};
static_assert(sizeof(SectionEntry) == 32);

// Maximum counts the reader accepts: far above any mobile level, low enough
// that no size product overflows 64 bits and a hostile file cannot ask for
// gigabytes of allocation.
constexpr uint32_t kMaxSections = 256;
constexpr uint32_t kMaxRecords = 1u << 24;
constexpr uint32_t kMaxTextureSize = 16384;
constexpr uint32_t kMaxSkinLutSize = 1024;  // per side of a SKIN record's LUT texture

// ---------------------------------------------------------------------------
// Section records. Blob references are byte offsets from the section start.

// STRS: no records (count = number of strings, informational); the section is
// a run of NUL-terminated UTF-8 strings. A StringRef is a byte offset into it;
// offset 0 is always the empty string.
using StringRef = uint32_t;

// META: exactly one MetaRecord, followed by `entryCount` MetaEntry pairs.
struct MetaRecord {
  uint32_t bakedEffects;  // BakedEffect bits
  float lumaMin;          // lightmap/probe luma L0 range (linear)
  float lumaMax;
  float texelsPerMeter;
  uint32_t bounceCount;
  uint32_t entryCount;
  uint32_t entryOffset;   // MetaEntry array, in this section
  uint32_t reserved;
};
static_assert(sizeof(MetaRecord) == 32);
struct MetaEntry {
  StringRef key;
  StringRef value;
};

// MESH: one record per mesh; its primitives are PRIM records [first, first+count).
struct MeshRecord {
  StringRef name;
  uint32_t firstPrimitive;
  uint32_t primitiveCount;
  uint32_t reserved;
  float boundsMin[3];
  float boundsMax[3];
  uint32_t reserved2[2];
};
static_assert(sizeof(MeshRecord) == 48);

// PRIM: one record per primitive; vertex streams and indices live in this
// section's blob, each at a 16-byte aligned offset, sizes implied by counts.
enum PrimitiveFlag : uint32_t {
  kPrimHasNormals = 1u << 0,     // oct snorm16x2, 4 bytes
  kPrimHasTangents = 1u << 1,    // oct snorm16x2 + snorm16 handedness + pad, 8 bytes
  kPrimHasUv0 = 1u << 2,
  kPrimHasUv1 = 1u << 3,         // lightmap UV
  kPrimHasCurvature = 1u << 4,   // unorm8, 1 byte
  kPrimFloatPositions = 1u << 5, // float32x3 (12 bytes) instead of unorm16x4 (8 bytes)
  kPrimFloatUv0 = 1u << 6,       // float32x2 instead of unorm16x2 in uvRange
  kPrimFloatUv1 = 1u << 7,
  kPrimIndices32 = 1u << 8,      // uint32 indices instead of uint16
  kPrimAllFlags = (1u << 9) - 1u,
};
enum StreamSlot : uint32_t { kStreamPosition, kStreamNormal, kStreamTangent, kStreamUv0, kStreamUv1,
                             kStreamCurvature, kStreamIndex, kStreamCount };
struct PrimitiveRecord {
  uint32_t vertexCount;
  uint32_t indexCount;       // multiple of 3 (triangle list)
  uint32_t material;         // MATL index or kNone (default material)
  uint32_t flags;            // PrimitiveFlag
  float positionOrigin[3];   // unorm16 positions decode to origin + q/65535 * extent
  float positionExtent[3];
  float uv0Origin[2];
  float uv0Extent[2];
  float uv1Origin[2];
  float uv1Extent[2];
  uint32_t streamOffset[kStreamCount];  // 0 when the stream is absent
  uint32_t reserved[3];
};
static_assert(sizeof(PrimitiveRecord) == 112);

// MATL
enum MaterialFlag : uint32_t { kMatDoubleSided = 1u << 0, kMatSkin = 1u << 1, kMatAllFlags = 3u };
enum TextureSlot : uint32_t { kSlotBaseColor, kSlotMetallicRoughness, kSlotNormal, kSlotOcclusion,
                              kSlotEmissive, kSlotCount };
struct TextureSlotRecord {
  uint32_t texture;   // TEXR index or kNone
  uint32_t texCoord;  // 0 or 1
  float offset[2];    // KHR_texture_transform
  float scale[2];
  float rotation;
  float strength;     // normal scale / occlusion strength, 1 otherwise
};
static_assert(sizeof(TextureSlotRecord) == 32);
struct MaterialRecord {
  StringRef name;
  uint32_t flags;       // MaterialFlag
  uint32_t alphaMode;   // AlphaMode
  float alphaCutoff;
  float baseColor[4];   // linear
  float emissive[3];    // linear radiance
  float metallic;
  float roughness;
  float skinCurvatureScale;
  uint32_t reserved[2];
  TextureSlotRecord slots[kSlotCount];
};
static_assert(sizeof(MaterialRecord) == 64 + 32 * kSlotCount);

// TEXR: RGBA8 images with their full or partial mip chain, level 0 first,
// levels packed back to back (each level is a multiple of 4 bytes).
struct TextureRecord {
  StringRef name;
  uint32_t width;
  uint32_t height;
  uint32_t mipCount;
  uint32_t colorSpace;  // ColorSpace
  uint32_t dataOffset;
  uint32_t dataSize;    // sum of the levels' w*h*4
  uint32_t reserved;
};
static_assert(sizeof(TextureRecord) == 32);

// INST: materialOffset points at `materialCount` u32 (one per primitive of the mesh).
struct InstanceRecord {
  StringRef name;
  uint32_t mesh;
  uint32_t lighting;        // InstanceLighting
  uint32_t lightmapPage;    // LMAP index, kNone unless lighting == Lightmapped
  float lightmapScaleOffset[4];  // uv1 * scale.xy + offset.zw -> page UV
  float transform[16];      // object -> world, column-major
  uint32_t materialOffset;
  uint32_t materialCount;
  uint32_t reserved[2];
};
static_assert(sizeof(InstanceRecord) == 112);

// LMAP: two RGBA8 images per page (SH luma; chroma + DF shadow), see docs/lightmap-encoding.md.
struct LightmapPageRecord {
  uint32_t width;
  uint32_t height;
  uint32_t image0Offset;
  uint32_t image1Offset;
};
static_assert(sizeof(LightmapPageRecord) == 16);

// PROB: probe grids; payloads of kProbePayloadSize bytes, x fastest then y then z.
struct ProbeGridRecord {
  float origin[3];
  float spacing[3];
  uint32_t counts[3];
  uint32_t dataOffset;
};
static_assert(sizeof(ProbeGridRecord) == 40);
constexpr uint32_t kProbePayloadSize = 16;

// SHDW: exactly one record.
struct StaticShadowRecord {
  float sunDirection[3];   // unit, the direction light travels (world)
  float sunColor[3];       // linear
  float sunIntensity;
  float dfSquareSize;      // metres (0.5 by default, docs/static-shadow.md)
  uint32_t dfGridSamples;  // per side of the square
  uint32_t shadowMapSize;  // texels per side of the bake's shadow map
  float dfEdge;            // value at the lit/shadow edge (0.5)
  float dynamicShadowDistance;  // metres; beyond it the static-only permutation
};
static_assert(sizeof(StaticShadowRecord) == 48);

// SKIN: one record per skin material.
struct SkinRecord {
  uint32_t material;
  float curvatureScale;
  float radiusMin;  // ring radius the curvature c in [0,1] maps onto (1/r = c*(1/rMin-1/rMax)+1/rMax)
  float radiusMax;
  // Since 1.1: TEXR index of the pre-integrated direct-term LUT (kNone: none).
  // Texel (i, j) of a W x H LUT holds D at N.L = 2 (i + 0.5) / W - 1 and
  // c = (j + 0.5) / H, so x = N.L * 0.5 + 0.5, y = c address it directly.
  uint32_t lutTexture;
};
static_assert(sizeof(SkinRecord) == 20);
inline constexpr uint32_t kSkinRecordSize10 = 16;  // 1.0 records end before lutTexture

// CAMR
struct CameraRecord {
  StringRef name;
  uint32_t projection;  // CameraProjection
  float yfov;
  float aspect;
  float znear;
  float zfar;
  float xmag;
  float ymag;
  float transform[16];  // camera -> world, column-major; looks down -Z
};
static_assert(sizeof(CameraRecord) == 96);

// ENVM (since 1.1): exactly one record, the sky prefiltered for GGX specular.
// The image is `size` texels wide and size*levelCount high, RGBA8 RGBM, row 0
// first; level k occupies rows [k*size, (k+1)*size), texel (i, j) of a level
// holds the radiance around octDecode(((i+0.5)/size)*2-1, ((j+0.5)/size)*2-1).
constexpr uint32_t kEnvironmentMinSize = 4;
constexpr uint32_t kEnvironmentMaxSize = 256;
constexpr uint32_t kEnvironmentMaxLevels = 8;
struct EnvironmentRecord {
  uint32_t size;            // texels per side of one level, power of two in [4, 256]
  uint32_t levelCount;      // roughness levels, 1..8
  float rgbmRange;          // M: radiance = rgb * a * M; finite, > 0
  uint32_t reserved0;
  float roughness[kEnvironmentMaxLevels];  // [0, levelCount) ascending in [0, 1], [0] == 0; the rest 0
  uint32_t dataOffset;      // the image, in this section
  uint32_t dataSize;        // size * size * levelCount * 4
  uint32_t reserved[2];
};
static_assert(sizeof(EnvironmentRecord) == 64);

}  // namespace glim::format
