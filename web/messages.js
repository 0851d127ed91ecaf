// Words a user understands for the core's error codes (core/mesh/status.h names),
// shown above the core's own precise message.

const explanations = {
  empty_input: 'The file is empty, or holds no geometry at all.',
  unknown_format: 'This is not a mesh file toricut can read. Use glTF / GLB, OBJ, PLY, STL or OFF.',
  truncated: 'The file is cut short: it ends before its own header says it should. It was probably not saved or downloaded completely.',
  bad_header: 'The file header is damaged or claims an impossible number of elements.',
  too_large: 'The mesh is larger than this page can handle.',
  parse_error: 'The file has a syntax error, so it cannot be read.',
  non_finite: 'Some vertex coordinates are not numbers (NaN or infinity).',
  index_out_of_range: 'A face refers to a vertex that does not exist.',
  bad_face: 'A face has fewer than three vertices.',
  no_triangles: 'The file holds no triangles (only points or lines, for example).',
  external_resource: 'This glTF file refers to separate files (such as a .bin buffer) that a single dropped file cannot bring along. Export it as one .glb file and drop that.',
  non_manifold_edge: 'Some edges are shared by more than two triangles (non-manifold), so the surface has no well-defined inside and no genus. Repair the mesh (e.g. remove duplicate or internal faces) and try again.',
  non_manifold_vertex: 'Some vertices join surface pieces that touch only at that point (non-manifold vertices).',
  non_orientable: 'The surface is one-sided, like a Möbius strip or a Klein bottle: it has no inside and outside, so it cannot be cut into tori.',
  genus_zero: 'The mesh has no handles (genus 0): there is nothing to cut into tori.',
  split_failed: 'The decomposition could not find a valid way to cut this mesh, even after refining it.',
  verify_failed: 'A result was computed, but the independent check rejected it, so it is not shown as correct.',
  out_of_memory: 'The mesh needs more memory than this browser tab can give. Try a smaller mesh, or the command-line tool.',
  invalid_argument: 'An option has an invalid value.',
  load_failed: 'The decomposition engine could not be loaded in this browser.',
  worker_failed: 'The decomposition engine stopped unexpectedly. It has been restarted; you can try again.',
  display_failed: 'The compressed glTF could not be decoded in the page.',
  fetch_failed: 'The mesh could not be downloaded.',
  cancelled: 'Cancelled.',
};

/** {title, detail} for a failed reply {code, message}. */
export function explainFailure(reply) {
  const code = (reply && reply.code) || 'worker_failed';
  return {
    title: explanations[code] || 'The mesh could not be processed.',
    detail: reply && reply.message ? String(reply.message) : '',
    code,
  };
}
