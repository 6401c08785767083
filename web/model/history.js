// Undo and redo over the page's state.  A change is recorded before it is
// applied (`before(kind)` takes a snapshot of the state as it stands);
// consecutive changes of the same kind — the keystrokes of one field, the
// moves of one drag — make one step until `settle()` (a commit: Enter,
// leaving a field, releasing a slider) or a change of another kind.

export function createHistory(take, limit = 200) {
  const past = [];
  const future = [];
  let open = null; // the kind of the step being made, or null

  return {
    /** Call before changing the state by a change of `kind`. */
    before(kind) {
      if (open === kind) return;
      past.push(take());
      if (past.length > limit) past.shift();
      future.length = 0;
      open = kind;
    },
    /** Ends the current step: the next change starts a new one. */
    settle() {
      open = null;
    },
    /** The state to go back to (null when there is none); the current one becomes redoable. */
    undo() {
      open = null;
      if (past.length === 0) return null;
      future.push(take());
      return past.pop();
    },
    /** The state undone last (null when there is none). */
    redo() {
      open = null;
      if (future.length === 0) return null;
      past.push(take());
      return future.pop();
    },
    get canUndo() {
      return past.length > 0;
    },
    get canRedo() {
      return future.length > 0;
    },
  };
}
