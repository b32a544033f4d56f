// The 3D view: the mesh lit and shaded (one colour per face corner, so that per-vertex and
// per-face results colour it alike), orbit / pan / zoom, picking through a BVH
// (three-mesh-bvh), and overlays: spots, contours, snakes, wireframes.

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { PLYLoader } from 'three/addons/loaders/PLYLoader.js';
import { acceleratedRaycast, computeBoundsTree, disposeBoundsTree } from 'three-mesh-bvh';

THREE.BufferGeometry.prototype.computeBoundsTree = computeBoundsTree;
THREE.BufferGeometry.prototype.disposeBoundsTree = disposeBoundsTree;
THREE.Mesh.prototype.raycast = acceleratedRaycast;

export const colours = {
  surface: [0.78, 0.78, 0.76],
  relief: [0.95, 0.55, 0.15],
  background: [0.62, 0.64, 0.68],
  outlier: [0.86, 0.0, 0.86],
  reliefSpot: 0xff7a1a,
  backgroundSpot: 0x2a7fff,
  contour: 0x12a150,
};

/** Distinct colours for part ids: hues a golden angle apart (as `partition` writes them). */
export function partColour(id) {
  return new THREE.Color().setHSL(((id * 137.508) % 360) / 360, 0.65, 0.6).toArray();
}

/** Blue (negative) - white - red (positive), saturating at |value| = scale. */
export function heatColour(value, scale) {
  const t = Math.max(-1, Math.min(1, value / scale));
  return t < 0 ? [1 + t, 1 + t, 1] : [1, 1 - t, 1 - t];
}

export class Viewer {
  constructor(canvas) {
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf4f4f2);
    this.camera = new THREE.PerspectiveCamera(35, 1, 0.01, 1000);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x666666, 1.6));
    this.light = new THREE.DirectionalLight(0xffffff, 1.6);
    this.camera.add(this.light);
    this.light.position.set(0.3, 0.6, 1);
    this.scene.add(this.camera);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.addEventListener('change', () => this.render());
    this.raycaster = new THREE.Raycaster();
    this.raycaster.firstHitOnly = true;
    this.overlays = new THREE.Group();
    this.scene.add(this.overlays);
    new ResizeObserver(() => this.resize()).observe(canvas);
    this.resize();
  }

  resize() {
    const canvas = this.renderer.domElement;
    const w = canvas.clientWidth || 1, h = canvas.clientHeight || 1;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() {
    if (!this.pending) {
      this.pending = true;
      requestAnimationFrame(() => {
        this.pending = false;
        this.renderer.render(this.scene, this.camera);
      });
    }
  }

  /** Shows a mesh { positions, indices }, smooth-shaded, and frames the camera on it. */
  setMesh({ positions, indices }) {
    this.positions = positions;
    this.indices = indices;
    this.vertexCount = positions.length / 3;
    this.build(false);
    this.paint(() => colours.surface);
    const { center, radius } = this.mesh.geometry.boundingSphere;
    this.radius = radius;
    this.controls.target.copy(center);
    this.camera.near = radius / 100;
    this.camera.far = radius * 100;
    this.camera.position.copy(center).add(new THREE.Vector3(0, 0, 3.2 * radius));
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.render();
  }

  /** Makes the drawn geometry from this.positions and this.indices: indexed, one colour per
   *  vertex (a sixth of the vertices to shade), or with `perFace` one vertex per face corner,
   *  so that faces can differ in colour (a partition's parts). */
  build(perFace) {
    const shownWire = this.wire?.visible;
    if (this.mesh) {
      this.scene.remove(this.mesh);
      this.mesh.geometry.disposeBoundsTree();
      this.mesh.geometry.dispose();
    }
    if (this.wire) {
      this.scene.remove(this.wire);
      this.wire.geometry.dispose();
      this.wire = null;
    }
    let geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(this.positions, 3));
    // a copy: the BVH reorders the geometry's index, the faces' ids stay those of this.indices
    geometry.setIndex(new THREE.BufferAttribute(this.indices.slice(), 1));
    geometry.computeVertexNormals();
    if (perFace) {
      geometry.setIndex(new THREE.BufferAttribute(this.indices, 1));
      const expanded = geometry.toNonIndexed();
      geometry.dispose();
      geometry = expanded;
    }
    const n = geometry.attributes.position.count;
    geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(3 * n), 3));
    geometry.computeBoundingSphere();
    this.perFace = perFace;
    this.mesh = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({
      vertexColors: true, roughness: 0.8, metalness: 0.0, side: THREE.DoubleSide,
      polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
    }));
    this.scene.add(this.mesh);
    if (shownWire) this.setWireframe(true);
    // the BVH (0.4 s at 1M triangles) after the first frame; a pick before it builds it
    requestAnimationFrame(() => setTimeout(() => this.mesh && this.surface()));
  }

  /** The mesh's BVH, built on first need: picking, nearest surface points. */
  surface() {
    const geometry = this.mesh.geometry;
    if (!geometry.boundsTree) geometry.computeBoundsTree();
    return geometry.boundsTree;
  }

  /** The corners of a face of the drawn geometry (a face index the BVH or a pick gave). */
  triangle(face) {
    const geometry = this.mesh.geometry, pos = geometry.attributes.position;
    const corner = (k) => new THREE.Vector3().fromBufferAttribute(
      pos, geometry.index ? geometry.index.getX(3 * face + k) : 3 * face + k);
    return new THREE.Triangle(corner(0), corner(1), corner(2));
  }

  /** Moves the mesh's vertices (a smoothed mesh of the same connectivity) or back. */
  setPositions(positions) {
    const colour = this.mesh.geometry.attributes.color.array.slice();
    this.positions = positions;
    this.build(this.perFace);
    this.mesh.geometry.attributes.color.array.set(colour);
    this.render();
  }

  /** Colours the mesh by colourOf(vertex, face): per vertex (face undefined), or with
   *  `perFace` per face corner. */
  paint(colourOf, perFace = false) {
    if (perFace !== this.perFace) this.build(perFace);
    const attribute = this.mesh.geometry.attributes.color;
    const out = attribute.array;
    if (perFace) {
      const indices = this.indices;
      for (let c = 0; c < indices.length; ++c) {
        const rgb = colourOf(indices[c], (c / 3) | 0);
        out[3 * c] = rgb[0];
        out[3 * c + 1] = rgb[1];
        out[3 * c + 2] = rgb[2];
      }
    } else {
      for (let v = 0; v < this.vertexCount; ++v) {
        const rgb = colourOf(v);
        out[3 * v] = rgb[0];
        out[3 * v + 1] = rgb[1];
        out[3 * v + 2] = rgb[2];
      }
    }
    attribute.needsUpdate = true;
    this.render();
  }

  /** Shows or hides the mesh's edges (made on first use: 3 per face to deduplicate). */
  setWireframe(on) {
    if (on && !this.wire && this.mesh) {
      this.wire = new THREE.LineSegments(new THREE.WireframeGeometry(this.mesh.geometry),
                                         new THREE.LineBasicMaterial({ color: 0x333333, transparent: true, opacity: 0.35 }));
      this.scene.add(this.wire);
    }
    if (this.wire) this.wire.visible = on;
    this.render();
  }

  /** The surface point under a pointer event: { point, normal, face } or null. */
  pick(event) {
    if (!this.mesh) return null;
    const rect = this.renderer.domElement.getBoundingClientRect();
    const ndc = new THREE.Vector2(((event.clientX - rect.left) / rect.width) * 2 - 1,
                                  -((event.clientY - rect.top) / rect.height) * 2 + 1);
    this.raycaster.setFromCamera(ndc, this.camera);
    this.surface();
    const hit = this.raycaster.intersectObject(this.mesh)[0];
    return hit ? { point: hit.point, normal: hit.face.normal.clone(), face: hit.faceIndex } : null;
  }

  /** The screen position (CSS pixels) of a point. */
  toScreen(point) {
    const rect = this.renderer.domElement.getBoundingClientRect();
    const p = point.clone().project(this.camera);
    return { x: rect.left + (p.x + 1) / 2 * rect.width, y: rect.top + (1 - p.y) / 2 * rect.height };
  }

  /** Replaces the overlays: spots as discs, contours as polylines with their points, a
   *  result's curves, a remeshed level's wireframe. They are drawn over the mesh (no depth
   *  test): a disc on a textured surface would be cut by every bump. */
  drawOverlays({ spots, contours, curves, levels }) {
    this.overlays.clear();
    const lift = (this.radius || 1) * 0.002;
    for (const spot of spots) {
      const disc = new THREE.Mesh(new THREE.CircleGeometry(spot.radius, 48),
                                  new THREE.MeshBasicMaterial({
                                    color: spot.kind === 'relief' ? colours.reliefSpot : colours.backgroundSpot,
                                    transparent: true, opacity: 0.45, side: THREE.DoubleSide,
                                  }));
      disc.position.copy(spot.center).addScaledVector(spot.normal, lift);
      disc.lookAt(disc.position.clone().add(spot.normal));
      this.overlays.add(disc);
    }
    for (const contour of contours) {
      const points = contour.points.map((p) => p.point.clone().addScaledVector(p.normal, lift));
      // the surface path the server joined the points by, or straight segments until it has
      const line = contour.path ? contour.path.map(([x, y, z]) => new THREE.Vector3(x, y, z)) : points;
      if (line.length > 1) {
        const kind = contour.closed ? THREE.LineLoop : THREE.Line;
        this.overlays.add(new kind(new THREE.BufferGeometry().setFromPoints(line),
                                   new THREE.LineBasicMaterial({ color: colours.contour })));
      }
      for (const p of points) {
        const dot = new THREE.Mesh(new THREE.SphereGeometry(lift * 4, 12, 8),
                                   new THREE.MeshBasicMaterial({ color: colours.contour }));
        dot.position.copy(p);
        this.overlays.add(dot);
      }
    }
    for (const curve of curves || []) {
      const points = curve.points.map(([x, y, z]) => new THREE.Vector3(x, y, z));
      const line = curve.closed ? THREE.LineLoop : THREE.Line;
      this.overlays.add(new line(new THREE.BufferGeometry().setFromPoints(points),
                                 new THREE.LineBasicMaterial({ color: 0xd01010 })));
    }
    this.overlays.traverse((o) => {
      if (!o.material) return;
      o.material.depthTest = false;
      o.material.depthWrite = false;
      o.renderOrder = 1;
    });
    if (levels) {  // depth-tested: the mesh's polygon offset keeps the front edges visible
      this.overlays.add(new THREE.LineSegments(new THREE.WireframeGeometry(levels),
                                               new THREE.LineBasicMaterial({ color: 0x1040c0 })));
    }
    this.render();
  }

  /** A PLY file's geometry (a remeshed level, the smoothed mesh). */
  static parsePly(bytes) {
    return new PLYLoader().parse(bytes);
  }
}
