"""The result of gaitscope.simulate: the CSV's columns as read-only numpy arrays."""

from collections.abc import Mapping

import numpy as np

from . import _core

_COLUMNS = tuple(_core.frame_columns())  # (name, kind), the frame-column table's order
_INDEX = {name: i for i, (name, _) in enumerate(_COLUMNS)}
_BRANCH_WORDS = np.array(["regular", "singular"])


class Walk(Mapping):
    """One walk, frame by frame: a mapping of each column of ``gaitscope simulate --csv``
    (``walk.columns``, in the CSV's order) to a read-only numpy array of length
    ``walk.frames``.

    Real columns (``theta_r_deg``, ``pelvis_x``, ...) are float64 views into one block
    (no copy per column); integer columns (``frame``, ``state``, ``direction``,
    ``singular_r`` ...) are int64 and the IK branch columns (``branch_r``, ``branch_l``) hold
    the CSV's words. ``walk.joints`` is the (frames, 13, 3) view of the joint positions in
    metres (joint order: ``walk.joint_names``). Every number equals the CSV's to the bit.
    """

    columns = tuple(name for name, _ in _COLUMNS)
    joint_names = tuple(name[:-2] for name in columns if name.endswith("_x"))

    def __init__(self, block):
        block.flags.writeable = False
        self._block = block
        self._cache = {}

    @property
    def frames(self):
        """The number of frames (rows of the CSV), frame 0 included."""
        return self._block.shape[0]

    @property
    def block(self):
        """The (frames, columns) float64 block every column is read from (read-only)."""
        return self._block

    @property
    def joints(self):
        """(frames, 13, 3) read-only view of the joint positions, metres (x, y, z)."""
        first = _INDEX[self.joint_names[0] + "_x"]
        return self._block[:, first:first + 3 * len(self.joint_names)].reshape(
            self.frames, len(self.joint_names), 3)

    def __getitem__(self, name):
        if name in self._cache:
            return self._cache[name]
        try:
            index = _INDEX[name]
        except (KeyError, TypeError):
            raise KeyError(f"{name!r}: not a column of the walk (columns: "
                           f"{', '.join(self.columns)})") from None
        kind = _COLUMNS[index][1]
        column = self._block[:, index]
        if kind == "integer":
            column = column.astype(np.int64)
        elif kind == "text":
            column = _BRANCH_WORDS[column.astype(np.intp)]
        column.flags.writeable = False
        self._cache[name] = column
        return column

    def __iter__(self):
        return iter(self.columns)

    def __len__(self):
        return len(self.columns)

    def __repr__(self):
        return f"<gaitscope.Walk: {self.frames} frames, {len(self.columns)} columns>"
