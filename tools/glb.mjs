// Reading a seat generate --glb file in Node (docs/viewer.md): the JSON
// chunk, and each accessor as a typed array (float and unsigned int, tightly
// packed, as seat writes them). For the .3dm exporter and the tests.
import { readFile } from 'node:fs/promises';

const COMPONENTS = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4 };
const ARRAYS = { 5126: Float32Array, 5125: Uint32Array, 5123: Uint16Array, 5121: Uint8Array };

export async function readGlb(path) {
  const bytes = await readFile(path);
  if (bytes.length < 20 || bytes.toString('latin1', 0, 4) !== 'glTF')
    throw new Error(`${path} is not a glTF binary (.glb)`);
  const jsonLength = bytes.readUInt32LE(12);
  const json = JSON.parse(bytes.toString('utf8', 20, 20 + jsonLength));
  const binAt = 20 + jsonLength;
  const bin = bytes.length > binAt + 8 ? bytes.subarray(binAt + 8, binAt + 8 + bytes.readUInt32LE(binAt)) : null;
  const accessor = (index) => {
    const a = json.accessors[index], view = json.bufferViews[a.bufferView];
    const Type = ARRAYS[a.componentType];
    const offset = bin.byteOffset + (view.byteOffset ?? 0) + (a.byteOffset ?? 0);
    const copy = new Uint8Array(a.count * COMPONENTS[a.type] * Type.BYTES_PER_ELEMENT);
    copy.set(new Uint8Array(bin.buffer, offset, copy.length));
    return new Type(copy.buffer);
  };
  // Each node that has a mesh: its name, extras and first primitive's arrays.
  const nodes = json.nodes.filter((n) => n.mesh !== undefined).map((n) => {
    const p = json.meshes[n.mesh].primitives[0];
    const attributes = Object.fromEntries(
      Object.entries(p.attributes).map(([name, index]) => [name, accessor(index)]));
    return { name: n.name, extras: n.extras ?? {}, mode: p.mode ?? 4, attributes,
             indices: p.indices !== undefined ? accessor(p.indices) : null };
  });
  const byRole = (role) => nodes.find((n) => n.extras.role === role);
  return { json, nodes, byRole, seat: json.asset?.extras?.seat ?? null };
}
