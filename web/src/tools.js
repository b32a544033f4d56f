// The user's input on the surface: training spots (click-and-drag: the centre where the button
// goes down, the radius as far as it is dragged) and contours (a click adds a point, a drag
// moves one), with spots.json and contour.json as docs/formats.md defines them.

import * as THREE from 'three';

/** The surface point nearest to p: { point, normal } (through the mesh's BVH). */
function onSurface(viewer, p) {
  const hit = viewer.surface().closestPointToPoint(p);
  const normal = viewer.triangle(hit.faceIndex).getNormal(new THREE.Vector3());
  return { point: hit.point.clone(), normal };
}

export class Annotations {
  /** pathsOf(contourJson) answers the surface paths of contours (the server's /paths). */
  constructor(viewer, onChange, pathsOf) {
    this.viewer = viewer;
    this.onChange = onChange;
    this.pathsOf = pathsOf;
    this.spots = [];     // { kind: 'relief'|'background', center, normal, radius }
    // { closed, points: [{ point, normal }], version (counts edits), path: [[x, y, z]] of
    //   version pathVersion, pathError }
    this.contours = [];
    this.current = -1;   // the contour that clicks extend
    this.tool = 'view';  // 'view' | 'relief' | 'background' | 'contour'
    this.curves = [];    // a result's curves, drawn with the input
    const canvas = viewer.renderer.domElement;
    canvas.addEventListener('pointerdown', (e) => this.down(e));
    canvas.addEventListener('pointermove', (e) => this.move(e));
    canvas.addEventListener('pointerup', (e) => this.up(e));
    canvas.addEventListener('dblclick', (e) => this.removePoint(e));
  }

  setTool(tool) {
    this.tool = tool;
    this.viewer.controls.enableRotate = tool === 'view';
  }

  changed() {
    this.viewer.drawOverlays({ spots: this.spots, contours: this.contours, curves: this.curves,
                               levels: this.levels });
    this.onChange();
    if (!this.drag) this.updatePaths();
  }

  /** Asks for the surface path of every contour edited since its last one; until it comes
   *  (or when the server refuses the contour, saying why in pathError) it is drawn straight. */
  updatePaths() {
    for (const contour of this.contours) {
      const version = contour.version;
      if (contour.pathVersion === version || contour.asked === version) continue;
      if (contour.points.length < (contour.closed ? 3 : 2)) {
        contour.path = null;
        contour.pathError = null;
        continue;
      }
      contour.asked = version;
      const json = { contours: [{ closed: contour.closed, points: contour.points.map((p) => p.point.toArray()) }] };
      this.pathsOf(json).then((answer) => {
        if (contour.version !== version) return;
        Object.assign(contour, { path: answer.contours[0].points, pathVersion: version, pathError: null });
        this.changed();
      }, (error) => {
        if (contour.version !== version) return;
        Object.assign(contour, { path: null, pathVersion: version, pathError: error.message });
        this.changed();
      });
    }
  }

  down(event) {
    if (this.tool === 'view' || event.button !== 0) return;
    const near = this.tool === 'contour' ? this.nearestPoint(event) : this.nearestSpot(event);
    if (near) {
      this.drag = near;
    } else {
      const hit = this.viewer.pick(event);
      if (!hit) return;
      if (this.tool === 'contour') {
        if (this.current < 0) {
          this.contours.push({ closed: this.closedContours !== false, points: [], version: 0 });
          this.current = this.contours.length - 1;
        }
        const contour = this.contours[this.current];
        contour.points.push({ point: hit.point, normal: hit.normal });
        ++contour.version;
      } else {
        const spot = { kind: this.tool, center: hit.point, normal: hit.normal, radius: 1e-6 };
        this.spots.push(spot);
        this.drag = { spot };
      }
    }
    event.target.setPointerCapture(event.pointerId);
    this.changed();
  }

  move(event) {
    if (!this.drag) return;
    const hit = this.viewer.pick(event);
    if (!hit) return;
    if (this.drag.spot) this.drag.spot.radius = hit.point.distanceTo(this.drag.spot.center);
    if (this.drag.centre) Object.assign(this.drag.centre, { center: hit.point, normal: hit.normal });
    if (this.drag.moving) {
      Object.assign(this.drag.moving, { point: hit.point, normal: hit.normal });
      ++this.drag.contour.version;
    }
    this.changed();
  }

  up() {
    if (!this.drag) return;
    const { spot } = this.drag;
    this.drag = null;
    // a click without a drag: a spot of a tenth of the mesh's mean edge length would cover
    // nothing; give it two edge lengths
    if (spot && spot.radius < 2 * this.edge) spot.radius = 2 * this.edge;
    this.changed();
  }

  /** The spot whose centre lies within 8 pixels of the pointer, if any: { centre }. */
  nearestSpot(event) {
    for (const spot of this.spots) {
      const s = this.viewer.toScreen(spot.center);
      if (Math.hypot(s.x - event.clientX, s.y - event.clientY) < 8) return { centre: spot };
    }
    return null;
  }

  /** The contour point within 8 pixels of the pointer, if any: { contour, moving }. */
  nearestPoint(event) {
    for (const contour of this.contours) {
      for (const p of contour.points) {
        const s = this.viewer.toScreen(p.point);
        if (Math.hypot(s.x - event.clientX, s.y - event.clientY) < 8) return { contour, moving: p };
      }
    }
    return null;
  }

  /** Deletes the contour point double-clicked (with its contour when too few remain). */
  removePoint(event) {
    if (this.tool !== 'contour') return;
    const near = this.nearestPoint(event);
    if (!near) return;
    const { contour, moving } = near;
    contour.points.splice(contour.points.indexOf(moving), 1);
    ++contour.version;
    if (contour.points.length === 0) this.removeContour(this.contours.indexOf(contour));
    else this.changed();
  }

  /** Ends the contour being drawn; the next click starts a new one. */
  finishContour() {
    this.current = -1;
    this.changed();
  }

  removeSpot(i) { this.spots.splice(i, 1); this.changed(); }
  removeContour(i) { this.contours.splice(i, 1); this.current = -1; this.changed(); }
  undoPoint() {
    const contour = this.contours[this.current >= 0 ? this.current : this.contours.length - 1];
    if (!contour) return;
    contour.points.pop();
    ++contour.version;
    if (contour.points.length === 0) this.removeContour(this.contours.indexOf(contour));
    else this.changed();
  }
  clear() { this.spots = []; this.contours = []; this.current = -1; this.curves = []; this.levels = null; }

  spotsJson() {
    const of = (kind) => this.spots.filter((s) => s.kind === kind)
      .map((s) => ({ center: s.center.toArray(), radius: s.radius }));
    return { relief: of('relief'), background: of('background') };
  }

  contourJson() {
    return { contours: this.contours.map((c) => ({ closed: c.closed, points: c.points.map((p) => p.point.toArray()) })) };
  }

  /** Takes spots.json's content (centres or vertex ids, snapped to the surface). */
  loadSpots(json, positions) {
    const spots = [];
    for (const kind of ['relief', 'background']) {
      for (const s of json[kind] || []) {
        const p = s.vertex !== undefined
          ? new THREE.Vector3().fromArray(positions, 3 * s.vertex) : new THREE.Vector3(...s.center);
        const { point, normal } = onSurface(this.viewer, p);
        spots.push({ kind, center: point, normal, radius: s.radius });
      }
    }
    this.spots = spots;
    this.changed();
  }

  loadContours(json) {
    this.contours = (json.contours || []).map((c) => ({
      closed: c.closed !== false,
      version: 0,
      points: c.points.map((p) => onSurface(this.viewer, new THREE.Vector3(...p))),
    }));
    this.current = -1;
    this.changed();
  }
}
