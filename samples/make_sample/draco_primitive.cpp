#include "samples/make_sample/draco_primitive.h"

#include <memory>

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>

namespace glim::sample {
namespace {

template <class Vec>
int addAttribute(draco::Mesh& mesh, draco::GeometryAttribute::Type type, const std::vector<Vec>& values) {
  if (values.empty()) return -1;
  constexpr int kComponents = Vec::length();
  draco::GeometryAttribute attribute;
  attribute.Init(type, nullptr, kComponents, draco::DT_FLOAT32, false, sizeof(float) * kComponents, 0);
  const int id = mesh.AddAttribute(attribute, /*identity_mapping=*/true, static_cast<uint32_t>(values.size()));
  draco::PointAttribute* stored = mesh.attribute(id);
  for (size_t i = 0; i < values.size(); ++i) {
    stored->SetAttributeValue(draco::AttributeValueIndex(static_cast<uint32_t>(i)), &values[i][0]);
  }
  return static_cast<int>(stored->unique_id());
}

}  // namespace

Result<DracoPrimitive> encodeDracoPrimitive(const MeshData& data, const std::string& label) {
  draco::Mesh mesh;
  mesh.set_num_points(static_cast<uint32_t>(data.vertexCount()));
  for (size_t t = 0; t < data.triangleCount(); ++t) {
    draco::Mesh::Face face;
    for (size_t c = 0; c < 3; ++c) face[c] = draco::PointIndex(data.indices[3 * t + c]);
    mesh.AddFace(face);
  }
  DracoPrimitive out;
  out.positionId = addAttribute(mesh, draco::GeometryAttribute::POSITION, data.positions);
  out.normalId = addAttribute(mesh, draco::GeometryAttribute::NORMAL, data.normals);
  out.uv0Id = addAttribute(mesh, draco::GeometryAttribute::TEX_COORD, data.uv0);
  out.uv1Id = addAttribute(mesh, draco::GeometryAttribute::TEX_COORD, data.uv1);

  draco::Encoder encoder;
  encoder.SetEncodingMethod(draco::MESH_EDGEBREAKER_ENCODING);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, kDracoPositionBits);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, kDracoNormalBits);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, kDracoTexCoordBits);
  draco::EncoderBuffer buffer;
  if (const draco::Status status = encoder.EncodeMeshToBuffer(mesh, &buffer); !status.ok()) {
    return makeError("mesh " + label + ": Draco encoding failed: " + status.error_msg_string());
  }
  out.bytes.assign(buffer.data(), buffer.data() + buffer.size());

  draco::DecoderBuffer encoded;
  encoded.Init(buffer.data(), buffer.size());
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&encoded);
  if (!decoded.ok()) {
    return makeError("mesh " + label + ": Draco payload does not decode: " + decoded.status().error_msg_string());
  }
  const draco::Mesh& back = *decoded.value();
  out.pointCount = back.num_points();
  out.triangleCount = back.num_faces();
  if (out.triangleCount != data.triangleCount()) {
    return makeError("mesh " + label + ": Draco round trip changed the triangle count");
  }
  const draco::PointAttribute* positions = back.GetAttributeByUniqueId(static_cast<uint32_t>(out.positionId));
  if (positions == nullptr) return makeError("mesh " + label + ": Draco round trip lost POSITION");
  for (draco::PointIndex p(0); p < back.num_points(); ++p) {
    glm::vec3 v;
    positions->GetMappedValue(p, &v[0]);
    out.positionMin = p.value() == 0 ? v : glm::min(out.positionMin, v);
    out.positionMax = p.value() == 0 ? v : glm::max(out.positionMax, v);
  }
  return out;
}

}  // namespace glim::sample
