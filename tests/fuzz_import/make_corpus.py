#!/usr/bin/env python3
"""Builds a libFuzzer seed corpus for fuzz_import at run time (nothing here is committed):
the hand-written seeds, plus every .glb under the shared assets and each .gltf there packed
into a self-contained .glb (its buffers moved into the BIN chunk), since the fuzzer refuses
external files.  usage: make_corpus.py OUT_DIR [ASSETS_DIR]"""
import json, os, shutil, struct, sys

def pack_glb(gltf_path):
    base = os.path.dirname(gltf_path)
    doc = json.load(open(gltf_path))
    bin_data = b""
    for view in doc.get("bufferViews", []):
        buf = doc["buffers"][view["buffer"]]
        if "uri" in buf and not buf["uri"].startswith("data:"):
            view["_offset"] = view.get("byteOffset", 0)
    blobs = []
    for buf in doc.get("buffers", []):
        uri = buf.get("uri", "")
        blobs.append(open(os.path.join(base, uri), "rb").read() if uri and not uri.startswith("data:") else None)
    # One BIN chunk: concatenate external buffers, rebase their views onto buffer 0.
    offsets = []
    for blob in blobs:
        offsets.append(len(bin_data))
        if blob is not None:
            bin_data += blob + b"\0" * (-len(blob) % 4)
    for view in doc.get("bufferViews", []):
        b = view["buffer"]
        if blobs[b] is not None:
            view["byteOffset"] = view.pop("_offset", view.get("byteOffset", 0)) + offsets[b]
            view["buffer"] = 0
    doc["buffers"] = [{"byteLength": len(bin_data)}]
    doc.pop("images", None)  # external images cannot be reached from memory anyway
    for t in doc.get("textures", []):
        t.pop("source", None)
    js = json.dumps(doc, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    out = struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(js) + 8 + len(bin_data))
    out += struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(bin_data), 0x004E4942) + bin_data
    return out

def main():
    out = sys.argv[1]
    assets = sys.argv[2] if len(sys.argv) > 2 else None
    os.makedirs(out, exist_ok=True)
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "seeds")
    for f in os.listdir(here):
        shutil.copy(os.path.join(here, f), out)
    if assets:
        for root, _, files in os.walk(assets):
            for f in files:
                p = os.path.join(root, f)
                tag = os.path.relpath(p, assets).replace(os.sep, "_")
                if f.endswith(".glb") and os.path.getsize(p) < 70_000:
                    shutil.copy(p, os.path.join(out, tag))
                elif f.endswith(".gltf"):
                    try:
                        data = pack_glb(p)
                    except (OSError, KeyError, ValueError):
                        continue
                    if len(data) < 70_000:
                        open(os.path.join(out, tag + ".glb"), "wb").write(data)

if __name__ == "__main__":
    main()
