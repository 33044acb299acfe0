#!/usr/bin/env node
// Rhino's .3dm from a `seat generate --glb` file (docs/viewer.md, "Rhino"),
// through npm's rhino3dm (McNeel's openNURBS): the seat surface as a Mesh on
// layer "seat surface", the control mesh as a quad Mesh on "control mesh"
// (what a user turns into a SubD: select it, ToSubD), the body on "body",
// vertex colours as in the glTF, Rhino's Z up with the person facing -Y (the
// Front view sees their face), in the units asked for (default metres). The
// seat's metrics go into the document's strings under "seat".
// usage: node tools/export_3dm.mjs SEAT.glb OUT.3dm [--units m|cm|mm|in|ft]
// Exit status: 0 written; 1 a file could not be read or written (nothing is
// left half-written: a temporary file is renamed); 2 a bad command line.
import { rename, rm, writeFile } from 'node:fs/promises';
import { basename, dirname, join } from 'node:path';
import rhino3dm from 'rhino3dm';
import { readGlb } from './glb.mjs';

// Rhino's name for each unit and how many of it make a metre.
export const UNITS = {
  m: ['Meters', 1], cm: ['Centimeters', 100], mm: ['Millimeters', 1000],
  in: ['Inches', 1 / 0.0254], ft: ['Feet', 1 / 0.3048],
};
export const LAYERS = [
  { role: 'seat_surface', layer: 'seat surface', colour: [182, 190, 204] },
  { role: 'control_mesh', layer: 'control mesh', colour: [230, 120, 30] },
  { role: 'body', layer: 'body', colour: [200, 170, 140] },
];

function usage(message) {
  console.error(`export_3dm: ${message}\nusage: node tools/export_3dm.mjs SEAT.glb OUT.3dm ` +
                `[--units ${Object.keys(UNITS).join('|')}]`);
  process.exit(2);
}

// glTF (Y up, facing +Z, left +X) to Rhino (Z up, facing -Y, left +X).
const toRhino = (p, i, scale) => [p[3 * i] * scale, -p[3 * i + 2] * scale, p[3 * i + 1] * scale];
// glTF's COLOR_0 is linear; Rhino's vertex colours are sRGB bytes.
const srgb = (c) => Math.round(255 * (c <= 0.0031308 ? 12.92 * c : 1.055 * c ** (1 / 2.4) - 0.055));

function mesh(rhino, node, scale, faces) {
  const m = new rhino.Mesh();
  const p = node.attributes.POSITION, n = node.attributes.NORMAL, c = node.attributes.COLOR_0;
  for (let i = 0; i < p.length / 3; ++i) m.vertices().add(...toRhino(p, i, scale));
  if (n) for (let i = 0; i < n.length / 3; ++i) m.normals().add(...toRhino(n, i, 1));
  if (c) for (let i = 0; i < c.length / 3; ++i) m.vertexColors().add(srgb(c[3 * i]), srgb(c[3 * i + 1]), srgb(c[3 * i + 2]));
  faces(m.faces());
  return m;
}

function triangles(indices) {
  return (faces) => {
    for (let i = 0; i + 2 < indices.length; i += 3) faces.addTriFace(indices[i], indices[i + 1], indices[i + 2]);
  };
}

function quads(list) {
  return (faces) => {
    for (let i = 0; i + 3 < list.length; i += 4) faces.addQuadFace(list[i], list[i + 1], list[i + 2], list[i + 3]);
  };
}

export async function build3dm(glb, unit) {
  const rhino = await rhino3dm();
  const [unitName, scale] = UNITS[unit];
  const doc = new rhino.File3dm();
  doc.settings().modelUnitSystem = rhino.UnitSystem[unitName];
  doc.settings().modelAbsoluteTolerance = 0.0001 * scale;
  for (const { role, layer, colour } of LAYERS) {
    const node = glb.byRole(role);
    if (!node) throw new Error(`the glb has no ${role} node: not written by seat generate --glb`);
    const l = new rhino.Layer();
    l.name = layer;
    l.color = { r: colour[0], g: colour[1], b: colour[2], a: 255 };
    const index = doc.layers().add(l);
    const faces = role === 'control_mesh' ? quads(node.extras.quads) : triangles(node.indices);
    const attributes = new rhino.ObjectAttributes();
    attributes.layerIndex = index;
    attributes.name = role === 'control_mesh' ? 'seat control mesh (ToSubD makes the SubD)' : layer;
    attributes.setUserString('seat.role', role);
    doc.objects().add(mesh(rhino, node, scale, faces), attributes);
  }
  doc.strings().set('seat', JSON.stringify({ name: glb.seat?.name, metrics: glb.seat?.metrics,
                                             validity: glb.seat?.validity, units: unit }));
  return doc.toByteArray();
}

async function main() {
  const args = process.argv.slice(2);
  let unit = 'm';
  const at = args.indexOf('--units');
  if (at >= 0) {
    unit = args[at + 1];
    args.splice(at, 2);
    if (!(unit in UNITS)) usage(`unknown unit "${unit}" (units: ${Object.keys(UNITS).join(', ')})`);
  }
  if (args.length !== 2) usage('give a .glb file and a .3dm file to write');
  const [input, output] = args;
  let glb;
  try {
    glb = await readGlb(input);
  } catch (e) {
    console.error(`export_3dm: cannot read ${input}: ${e.message}`);
    process.exit(1);
  }
  const temporary = join(dirname(output), `.${basename(output)}.${process.pid}`);
  try {
    await writeFile(temporary, await build3dm(glb, unit));
    await rename(temporary, output);
  } catch (e) {
    await rm(temporary, { force: true });
    console.error(`export_3dm: cannot write ${output}: ${e.message}`);
    process.exit(1);
  }
  console.log(`export_3dm: wrote ${output} (${unit}): seat surface, control mesh, body`);
}

if (process.argv[1] && import.meta.url.endsWith(basename(process.argv[1]))) main();
