#include "cooker/import/draco_primitive.h"

#include <draco/compression/decode.h>

namespace glim::cook::detail {
namespace {

// Draco meshes are bounded by their compressed size only loosely; refuse
// decoded sizes no real level has, before allocating for them.
constexpr size_t kMaxDracoPoints = size_t(1) << 24;

int componentsOf(const std::string& semantic) {
  if (semantic == "POSITION" || semantic == "NORMAL") return 3;
  if (semantic == "TANGENT") return 4;
  if (semantic == "TEXCOORD_0" || semantic == "TEXCOORD_1") return 2;
  return 0;  // attributes glim does not read
}

std::vector<float>* streamOf(VertexStreams& s, const std::string& semantic) {
  if (semantic == "POSITION") return &s.positions;
  if (semantic == "NORMAL") return &s.normals;
  if (semantic == "TANGENT") return &s.tangents;
  if (semantic == "TEXCOORD_0") return &s.uv0;
  if (semantic == "TEXCOORD_1") return &s.uv1;
  return nullptr;
}

}  // namespace

Result<VertexStreams> decodeDracoPrimitive(const ImportContext& ctx, const DracoExtension& ext,
                                           const std::string& element) {
  const auto& m = *ctx.model;
  const std::string el = element + " KHR_draco_mesh_compression";
  // readGltfSource checked the bufferView against the JSON; check the loaded bytes again.
  if (ext.bufferView < 0 || size_t(ext.bufferView) >= m.bufferViews.size())
    return ctx.error(el, "bufferView " + std::to_string(ext.bufferView) + " does not exist");
  const auto& view = m.bufferViews[size_t(ext.bufferView)];
  if (view.buffer < 0 || size_t(view.buffer) >= m.buffers.size())
    return ctx.error(el, "bufferView names a missing buffer");
  const auto& buffer = m.buffers[size_t(view.buffer)];
  if (view.byteOffset > buffer.data.size() || view.byteLength > buffer.data.size() - view.byteOffset)
    return ctx.error(el, "bufferView " + std::to_string(ext.bufferView) + " runs past the end of its buffer");

  draco::DecoderBuffer in;
  in.Init(reinterpret_cast<const char*>(buffer.data.data() + view.byteOffset), view.byteLength);
  auto type = draco::Decoder::GetEncodedGeometryType(&in);
  if (!type.ok()) return ctx.error(el, "not Draco data: " + type.status().error_msg_string());
  if (type.value() != draco::TRIANGULAR_MESH) return ctx.error(el, "Draco data is not a triangle mesh");
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&in);
  if (!decoded.ok()) return ctx.error(el, "Draco decode failed: " + decoded.status().error_msg_string());
  const draco::Mesh& mesh = *decoded.value();
  const size_t points = mesh.num_points();
  if (points > kMaxDracoPoints) return ctx.error(el, "implausibly many points (" + std::to_string(points) + ")");

  VertexStreams out;
  for (const auto& [semantic, id] : ext.attributes) {
    std::vector<float>* stream = streamOf(out, semantic);
    if (!stream) continue;
    const int n = componentsOf(semantic);
    const draco::PointAttribute* att = mesh.GetAttributeByUniqueId(uint32_t(id));
    if (!att) return ctx.error(el, semantic + ": Draco attribute id " + std::to_string(id) + " is not in the data");
    if (att->num_components() != n)
      return ctx.error(el, semantic + ": Draco attribute has " + std::to_string(int(att->num_components())) +
                               " components, glTF needs " + std::to_string(n));
    stream->resize(points * size_t(n));
    for (size_t i = 0; i < points; ++i) {
      const draco::AttributeValueIndex v = att->mapped_index(draco::PointIndex(uint32_t(i)));
      if (v.value() >= att->size() ||
          !att->ConvertValue<float>(v, int8_t(n), stream->data() + i * size_t(n)))
        return ctx.error(el, semantic + ": value " + std::to_string(i) + " could not be decoded");
    }
  }
  // A Draco triangle mesh always carries its faces, whether or not the glTF
  // primitive names an indices accessor.
  out.indexed = true;
  out.indices.reserve(size_t(mesh.num_faces()) * 3);
  for (uint32_t f = 0; f < mesh.num_faces(); ++f) {
    const auto& face = mesh.face(draco::FaceIndex(f));
    for (int k = 0; k < 3; ++k) out.indices.push_back(face[size_t(k)].value());
  }
  return out;
}

}  // namespace glim::cook::detail
