#!/usr/bin/env node
// Reads a .3dm back with rhino3dm and checks it against the .glb it was
// made from (docs/viewer.md, "Tests"): the model units, the three layers,
// one mesh on each, each mesh's vertex and face counts (the control mesh's
// faces quads), and the body's bounding box in those units. Prints what it
// read; exits 1 on the first mismatch.
// usage: node tools/check_3dm.mjs FILE.3dm SEAT.glb --units m|cm|mm|in|ft
import { readFile } from 'node:fs/promises';
import rhino3dm from 'rhino3dm';
import { readGlb } from './glb.mjs';
import { LAYERS, UNITS } from './export_3dm.mjs';

function fail(message) {
  console.error(`check_3dm: ${message}`);
  process.exit(1);
}

const args = process.argv.slice(2);
const at = args.indexOf('--units');
const unit = at >= 0 ? args.splice(at, 2)[1] : 'm';
if (args.length !== 2 || !(unit in UNITS)) fail('usage: node tools/check_3dm.mjs FILE.3dm SEAT.glb --units UNIT');
const [path3dm, pathGlb] = args;
const [unitName, scale] = UNITS[unit];
const rhino = await rhino3dm();
const glb = await readGlb(pathGlb);
const doc = rhino.File3dm.fromByteArray(new Uint8Array(await readFile(path3dm)));
if (!doc) fail(`${path3dm} is not a .3dm file rhino3dm can read`);

const units = doc.settings().modelUnitSystem;
const unitNames = Object.keys(rhino.UnitSystem).filter((k) => rhino.UnitSystem[k] === units);
console.log(`${path3dm}: model units ${unitNames.join('/') || String(units)}, ` +
            `${doc.layers().count} layers, ${doc.objects().count} objects`);
if (units !== rhino.UnitSystem[unitName]) fail(`model units are not ${unitName}`);
if (doc.layers().count !== LAYERS.length) fail(`${doc.layers().count} layers, expected ${LAYERS.length}`);
if (doc.objects().count !== LAYERS.length) fail(`${doc.objects().count} objects, expected ${LAYERS.length}`);

for (let i = 0; i < LAYERS.length; ++i) {
  const { role, layer } = LAYERS[i];
  const l = doc.layers().get(i);
  if (l.name !== layer) fail(`layer ${i} is "${l.name}", expected "${layer}"`);
  const objects = [];
  for (let k = 0; k < doc.objects().count; ++k) {
    const o = doc.objects().get(k);
    if (o.attributes().layerIndex === i) objects.push(o);
  }
  if (objects.length !== 1) fail(`layer "${layer}" holds ${objects.length} objects, expected 1`);
  const mesh = objects[0].geometry();
  if (mesh.objectType !== rhino.ObjectType.Mesh) fail(`the object on "${layer}" is not a Mesh`);
  const node = glb.byRole(role);
  const vertices = node.attributes.POSITION.length / 3;
  const faces = role === 'control_mesh' ? node.extras.quads.length / 4 : node.indices.length / 3;
  const f = mesh.faces();
  console.log(`  layer "${layer}": Mesh "${objects[0].attributes().name}", ${mesh.vertices().count} ` +
              `vertices, ${f.count} faces (${f.quadCount} quads, ${f.triangleCount} triangles), ` +
              `${mesh.vertexColors().count} colours`);
  if (mesh.vertices().count !== vertices) fail(`"${layer}": ${mesh.vertices().count} vertices, the glb ${vertices}`);
  if (f.count !== faces) fail(`"${layer}": ${f.count} faces, the glb ${faces}`);
  if (role === 'control_mesh' && f.quadCount !== faces) fail(`"${layer}": not all faces are quads`);
  if (role === 'body') {
    // The glb's POSITION bounds (glTF axes, metres) in Rhino's axes and units.
    const a = glb.json.accessors[glb.json.meshes[glb.json.nodes.find((n) => n.extras?.role === 'body').mesh]
      .primitives[0].attributes.POSITION];
    const expected = [[a.min[0], a.max[0]], [-a.max[2], -a.min[2]], [a.min[1], a.max[1]]]
      .map(([lo, hi]) => [lo * scale, hi * scale]);
    const box = mesh.getBoundingBox();
    const got = [[box.min[0], box.max[0]], [box.min[1], box.max[1]], [box.min[2], box.max[2]]];
    for (let k = 0; k < 3; ++k)
      for (let e = 0; e < 2; ++e)
        if (Math.abs(got[k][e] - expected[k][e]) > 1e-5 * scale)
          fail(`the body's box ${JSON.stringify(got)} is not the glb's ${JSON.stringify(expected)} ${unit}`);
    console.log(`  body box ${got.map(([lo, hi]) => `${lo.toFixed(1)}..${hi.toFixed(1)}`).join(' x ')} ${unit}` +
                ` (Z up, the person facing -Y)`);
  }
}
// The document strings by key ("get" answers [key, value] by index).
let seat = null;
for (let i = 0; i < doc.strings().count; ++i) {
  const [key, value] = doc.strings().get(i);
  if (key === 'seat') seat = JSON.parse(value);
}
if (!seat || seat.name !== glb.seat.name) fail('the document strings lack the seat summary');
console.log(`  document string "seat": ${seat.name}, supported weight share ` +
            `${(100 * seat.metrics.supported_weight_share).toFixed(1)} %`);
console.log('check_3dm: round trip matches');
