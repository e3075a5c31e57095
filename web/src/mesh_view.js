// A mesh drawn into a 2D canvas through the shared renderer: framed by its bounding sphere, lit
// from the camera, and, when interactive, turned by dragging (OrbitControls on the canvas).
import { AmbientLight, DirectionalLight, PerspectiveCamera, Scene, Vector3 } from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

export class MeshView {
  constructor(sharedRenderer, canvas, mesh, { interactive = false } = {}) {
    this.shared = sharedRenderer;
    this.canvas = canvas;
    this.mesh = mesh;
    this.scene = new Scene();
    this.scene.add(mesh, new AmbientLight(0xffffff, 1.2));
    const sphere = mesh.geometry.boundingSphere;
    this.camera = new PerspectiveCamera(35, canvas.width / canvas.height, sphere.radius / 50, sphere.radius * 20);
    const { view, up } = viewDirection(mesh.geometry);
    this.camera.up.copy(up);
    this.camera.position.copy(sphere.center).addScaledVector(view, sphere.radius * 3.3);
    this.camera.lookAt(sphere.center);
    const light = new DirectionalLight(0xffffff, 2.2);
    light.position.set(1, 1, 2);
    this.camera.add(light);
    this.scene.add(this.camera);
    if (interactive) {
      this.controls = new OrbitControls(this.camera, canvas);
      this.controls.target.copy(sphere.center);
      this.controls.update();
      this.controls.addEventListener("change", () => this.draw());
    }
    this.draw();
  }

  draw() {
    this.shared.draw(this.scene, this.camera, this.canvas);
  }

  dispose() {
    this.controls?.dispose();
    this.mesh.geometry.dispose();
    this.mesh.material.dispose();
  }
}

// Looks along the bounding box's thinnest axis, so that the silhouette is the largest (a horse
// from the side, not from above), with z up when z is not that axis, else y.
function viewDirection(geometry) {
  geometry.computeBoundingBox();
  const size = geometry.boundingBox.getSize(new Vector3()).toArray();
  const thinnest = size.indexOf(Math.min(...size));
  const axis = (i) => new Vector3().setComponent(i, 1);
  return { view: axis(thinnest), up: axis(thinnest === 2 ? 1 : 2) };
}

// Wipes what a view drew, so that a canvas never shows a model other than the one named.
export function blankCanvas(canvas) {
  canvas.getContext("2d").clearRect(0, 0, canvas.width, canvas.height);
}
