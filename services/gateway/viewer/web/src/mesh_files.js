// Mesh files in and out of the viewer: an uploaded OBJ or PLY as the contract's Mesh, and the
// gateway's glTF binary scene as three.js objects.
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OBJLoader } from 'three/addons/loaders/OBJLoader.js';
import { PLYLoader } from 'three/addons/loaders/PLYLoader.js';
import { mergeVertices } from 'three/addons/utils/BufferGeometryUtils.js';

// An OBJ or PLY file as the contract's Mesh: packed xyz and triangle indices (vertices merged).
export function meshFromFile(name, buffer) {
  let geometry;
  if (name.toLowerCase().endsWith('.ply')) {
    geometry = new PLYLoader().parse(buffer);
  } else if (name.toLowerCase().endsWith('.obj')) {
    const group = new OBJLoader().parse(new TextDecoder().decode(buffer));
    const parts = [];
    group.traverse((o) => { if (o.isMesh) parts.push(o.geometry); });
    if (parts.length === 0) throw new Error(`${name}: no faces`);
    geometry = parts[0];
    if (parts.length > 1) throw new Error(`${name}: ${parts.length} objects; one mesh expected`);
  } else {
    throw new Error(`${name}: the name must end in .obj or .ply`);
  }
  for (const key of Object.keys(geometry.attributes)) {
    if (key !== 'position') geometry.deleteAttribute(key);
  }
  geometry = mergeVertices(geometry);
  const position = geometry.attributes.position;
  const vertices = Array.from(position.array.slice(0, position.count * 3));
  let triangles;
  if (geometry.index) {
    triangles = Array.from(geometry.index.array);
  } else {
    triangles = Array.from({ length: position.count }, (_, i) => i);
  }
  if (triangles.length < 3) throw new Error(`${name}: no triangles`);
  return { vertices, triangles };
}

export function parseGlb(buffer) {
  return new Promise((resolve, reject) => {
    new GLTFLoader().parse(buffer, '', resolve, (e) => reject(new Error(`glb: ${e.message || e}`)));
  });
}
