"""A build without VTK (-DGAITSCOPE_WITH_VTK=OFF): the walk works, render and export say
why they cannot (registered only in such a build, tests/python/CMakeLists.txt)."""
import pytest

import gaitscope


def test_walk_works_without_vtk():
    walk = gaitscope.simulate(overrides={"cycles": 1})
    assert walk.frames > 1
    assert walk["frame"][0] == 0


@pytest.mark.parametrize("call", [gaitscope.render, gaitscope.export])
def test_render_and_export_name_the_missing_vtk(call, tmp_path):
    kwargs = {"out": str(tmp_path / "out")} if call is gaitscope.export else {}
    with pytest.raises(RuntimeError, match="^gaitscope: render and export need a "
                       "gaitscope built with VTK"):
        call(**kwargs)
    assert not (tmp_path / "out").exists()
