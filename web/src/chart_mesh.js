// A three.js mesh of an analysed model ({positions, triangles, face_charts, chart_types} from the
// API), each triangle in the colour of its chart. Triangles are not shared, so that colours stop
// at chart boundaries.
import {
  BufferAttribute,
  BufferGeometry,
  DoubleSide,
  Mesh,
  MeshLambertMaterial,
} from "three";

export function chartMesh(geometry, colourOfChart) {
  const { positions, triangles } = geometry;
  const corners = new Float32Array(triangles.length * 3);
  for (let i = 0; i < triangles.length; ++i)
    corners.set(positions.slice(triangles[i] * 3, triangles[i] * 3 + 3), i * 3);
  const buffer = new BufferGeometry();
  buffer.setAttribute("position", new BufferAttribute(corners, 3));
  buffer.setAttribute("color", new BufferAttribute(new Float32Array(corners.length), 3));
  buffer.computeVertexNormals();
  buffer.computeBoundingSphere();
  const mesh = new Mesh(buffer, new MeshLambertMaterial({ vertexColors: true, side: DoubleSide }));
  paintCharts(mesh, geometry.face_charts, colourOfChart);
  return mesh;
}

// Recolours every triangle: colourOfChart(chart id) gives a three.js Color.
export function paintCharts(mesh, faceCharts, colourOfChart) {
  const colours = mesh.geometry.getAttribute("color");
  for (let t = 0; t < faceCharts.length; ++t) {
    const c = colourOfChart(faceCharts[t]);
    for (let corner = 0; corner < 3; ++corner) colours.setXYZ(t * 3 + corner, c.r, c.g, c.b);
  }
  colours.needsUpdate = true;
}
