// Hand-written TypeScript declarations for web/toricut.js (the embeddable API).
// JSON shapes: docs/info-schema.md and README "decompose JSON schema".

export interface ToricutOptions {
  /** Eq. (1): weight of the distance-to-tunnels term (cuts pushed midway between tunnels; default 4). */
  alpha?: number;
  /** Eq. (1): weight of the minimum-curvature term (cuts along concave creases; default 0.5). */
  beta?: number;
  /** Cut loops never share a vertex (default false: touching cuts allowed). */
  disjoint?: boolean;
  /** Weld vertices closer than this absolute distance; 0 = exact positions (default 0). */
  weldTolerance?: number;
  /** Algorithm 1 iteration cap, 1..10000 (default 6). */
  maxIterations?: number;
  /** Rounds of local refinement allowed where the seeds do not fit, 0..4 (default 4). */
  maxRefinements?: number;
  /** Return the seed and min-cut stages' diagnostics as `trace`, also with a failure (default false). */
  trace?: boolean;
  /** Straighten the borders inside the faces next to them, splitting those faces; the result (`refined`, with `mesh`) is certified on that mesh (docs/algorithm.md §6.9; default false). */
  smoothBorders?: boolean;
}

export declare const defaultOptions: Readonly<Required<Omit<ToricutOptions, 'maxIterations' | 'maxRefinements' | 'trace'>>>;

/** Stable error code names (core/mesh/status.h), plus the API's own. */
export type ErrorCode =
  | 'empty_input' | 'unknown_format' | 'truncated' | 'bad_header' | 'too_large' | 'parse_error' | 'non_finite'
  | 'index_out_of_range' | 'bad_face' | 'no_triangles' | 'external_resource' | 'non_manifold_edge'
  | 'non_manifold_vertex' | 'non_orientable' | 'genus_zero' | 'split_failed' | 'verify_failed' | 'out_of_memory'
  | 'io_error' | 'invalid_argument'
  // from toricut.js itself:
  | 'cancelled' | 'disposed' | 'worker_failed' | 'load_failed' | 'bad_reply';

export interface Failure {
  ok: false;
  code: ErrorCode | string;
  message: string;
  /** Only from decompose() with the `trace` option. */
  trace?: string[];
}

export type Vec3 = [number, number, number];
/** A loop or path on the surface, as points. */
export type Polyline = Vec3[];

export interface InputInfo {
  format: 'obj' | 'gltf' | 'glb' | 'ply' | 'stl' | 'off' | string;
  fileVertices: number;
  fileFaces: number;
  /** Triangles after fan triangulation: the length of `labels`. */
  triangles: number;
  mergedVertices: number;
}

export interface InfoComponent {
  faces: number;
  vertices: number;
  edges: number;
  boundaryEdges: number;
  boundaryLoops: number;
  euler: number;
  manifold: boolean;
  orientable: boolean;
  genus: number | null;
  genusUndefinedReason?: string;
}

/** Diagnosis report (docs/info-schema.md). */
export interface InfoReport {
  ok: true;
  input: InputInfo;
  vertices: number;
  edges: number;
  faces: number;
  euler: number;
  unreferencedVertices: number;
  invalidFaces: number;
  degenerateFaces: number;
  zeroAreaFaces: number;
  duplicateFaces: number;
  oppositeDuplicateFaces: number;
  nonManifoldEdges: { count: number; first: [number, number][] };
  nonManifoldVertices: { count: number; first: number[] };
  splitVertices: number;
  boundaryEdges: number;
  boundaryLoops: number;
  orientable: boolean;
  consistentlyOriented: boolean;
  inconsistentEdges: number;
  flippedFaces: number | null;
  componentCount: number;
  components: InfoComponent[];
  genus: number | null;
  boundingBox: { min: Vec3; max: Vec3 } | null;
  decomposable: boolean;
  reasonCode: string;
  /** Why (not) decomposable, in words a user understands. */
  reason: string;
  warnings: string[];
}

export interface ResultPart {
  label: number;
  component: number;
  faces: number;
  area: number;
  genus: number;
  boundaryLoops: number;
}

export interface Certificate {
  ok: boolean;
  inputGenus: number;
  parts: number;
  cutsClosed: boolean;
  cyclesIndependent: boolean;
  /** O-7e: one terminal loop inside each part, pairwise vertex-disjoint, GF(2)-independent. */
  terminalsOk: boolean;
  cycleRank: number;
  failures: string[];
  partList: { label: number; component: number; faces: number; euler: number; boundaryLoops: number; genus: number; connected: boolean }[];
}

/** One connected component of the input (docs/decompose-schema.md). */
export interface DecomposeComponent {
  genus: number;
  faces: number;
  boundaryLoops: number;
  /** Its parts are labels firstLabel .. firstLabel + genus - 1 (-1 for genus 0). */
  firstLabel: number;
  pureTunnels: number;
  pureHandles: number;
  neither: number;
  iterations: number;
  goodCycles: number;
  terminalsFromBasis: number;
  terminalsExtracted: number;
  /** How the seeds (one per part) were made: round a terminal tunnel, or round a shortest loop
   * (docs/algorithm.md §6.1–6.2); afterRipUp: of them, seeds squeezed between seeds, placed after
   * those were taken out and placed again. */
  seedSource: { terminals: number; loops: number; afterRipUp: number };
  /** Min-cuts between the seeds. */
  maxFlows: number;
  repaired?: Record<string, number>;
  [key: string]: unknown;
}

/** Decomposition result (README "decompose JSON schema"). */
export interface DecomposeResult {
  ok: true;
  input: InputInfo;
  genus: number;
  numParts: number;
  /** Torus label per input triangle (per refined triangle when `refined`); -1 = in a genus-0 component. */
  labels: number[];
  parts: ResultPart[];
  components: DecomposeComponent[];
  /**
   * Border length and bounding-box diagonal of the result's mesh, and where the borders lie
   * (docs/decompose-schema.md, core/verify/border_measures.h): balance in [0, 1] (1 = midway
   * between tunnels), largest / mean part area, fraction of the border length on concave creases, and
   * the border turn (docs/algorithm.md §6.9): mean and 95th percentile in degrees over `turnVertices`
   * border vertices where two parts meet.
   */
  measures: {
    bboxDiagonal: number; cutLength: number; balance: number; largestPartAreaRatio: number; creaseFraction: number;
    turnMean: number; turnP95: number; turnMax: number; turnSharpFraction: number; turnVertices: number;
  };
  cuts: Polyline[];
  cutVertices: number[][];
  cutsClosed: boolean[];
  tunnels: Polyline[];
  tunnelVertices: number[][];
  handles: Polyline[];
  handleVertices: number[][];
  otherCycles: Polyline[];
  terminals: Polyline[];
  certificate: Certificate;
  /** Milliseconds. */
  timings: { pre: number; cycles: number; decomp: number; verify: number; total: number };
  options: Required<ToricutOptions>;
  /** The labels refer to a refined mesh: refinementLevels > 0 or smoothedBorders > 0. */
  refined: boolean;
  refinementLevels: number;
  /** With `smoothBorders`: the borders straightened inside faces (0: none could be, see `warnings`). */
  smoothedBorders: number;
  /** The refined mesh (flat arrays), only when `refined`; inputTriangle[t] is the input triangle that t lies in. */
  mesh?: { positions: number[]; triangles: number[]; inputTriangle: number[] };
  warnings: string[];
  /** Only with the `trace` option: the seed and min-cut stages' diagnostics. */
  trace?: string[];
}

/** The certificate rejected the result: the result is still there, marked. */
export interface VerifyFailure extends Omit<DecomposeResult, 'ok'> {
  ok: false;
  code: 'verify_failed';
  message: string;
}

export interface GeneratedMesh {
  ok: true;
  positions: Float64Array;
  triangles: Int32Array;
}

/**
 * The mesh as the core reads and welds it: `labels` of a decomposition index its triangles.
 * `normals` and `uvs` are the file's own, per triangle corner in the order of `triangles`
 * (corner i of triangle t at 3t + i), present only when the file gives one for every corner:
 * OBJ `vn` / `vt` (through `f v/vt/vn`), PLY `nx ny nz` and `u v` (`s t`, `texture_u texture_v`),
 * glTF NORMAL / TEXCOORD_0 (normals by each node's normal matrix), STL facet normals (none when
 * a facet's is 0 0 0); OFF none. UVs have v up, as in OBJ (glTF's v is returned as 1 − v).
 * The welded topology (`positions`, `triangles`) is the same with or without them.
 */
export interface ReadMesh extends GeneratedMesh {
  format: InputInfo['format'];
  /** 9 per triangle (x, y, z per corner), as in the file (glTF's renormalised). */
  normals?: Float32Array;
  /** 6 per triangle (u, v per corner). */
  uvs?: Float32Array;
  /** With `diagnose: true`: what info() returns for the same bytes, from this one reading of the file. */
  info?: InfoReport | Failure;
}

export type GeneratorKind = 'torus' | 'plate' | 'grid' | 'chain' | 'trefoil' | 'rings' | 'dumbbell';

export type ProgressCallback = (
  stage: 'read' | 'diagnose' | 'curvature' | 'cycles' | 'classify' | 'geodesics' | 'cuts' | 'verify' | string,
  fraction: number,
) => void;

export type Bytes = Uint8Array | ArrayBuffer | ArrayBufferView;

export interface Toricut {
  /** Diagnosis (read, weld, topology). Only `weldTolerance` of the options applies. */
  info(bytes: Bytes, fileName: string, options?: Pick<ToricutOptions, 'weldTolerance'>): Promise<InfoReport | Failure>;
  /** Decomposition into tori; `onProgress` is called during the run. */
  decompose(bytes: Bytes, fileName: string, options?: ToricutOptions, onProgress?: ProgressCallback):
    Promise<DecomposeResult | VerifyFailure | Failure>;
  /** A procedural mesh; params by name (holes, rows, cols, k, resolution, noise, ...). */
  generate(kind: GeneratorKind | string, params?: Record<string, number>): Promise<GeneratedMesh | Failure>;
  /**
   * The core's reading of a file (welded, triangles in the order `labels` refer to). Of the options only
   * `weldTolerance` applies; `diagnose: true` adds `info` (the diagnosis), so the file is read once for both.
   */
  read(bytes: Bytes, fileName: string, options?: Pick<ToricutOptions, 'weldTolerance'> & { diagnose?: boolean }):
    Promise<ReadMesh | Failure>;
  /** The core's version string. */
  version(): Promise<string | Failure>;
  /** Browser: ends the running call (it resolves {ok:false, code:'cancelled'}) and starts a fresh worker. Node: no-op. */
  cancel(): void;
  /** Ends the worker; later calls resolve {ok:false, code:'disposed'}. */
  dispose(): void;
}

export interface CreateOptions {
  /** URL of web/worker.js (browser only; default: next to toricut.js). */
  workerUrl?: string | URL;
  /** URL (browser) or path / file URL (Node) of toricut_core.wasm (default: web/wasm/ next to toricut.js). */
  wasmUrl?: string | URL;
}

export declare function createToricut(options?: CreateOptions): Promise<Toricut>;
