"""Interactive controls for the lessons, built so that they also run headless.

Each builder returns the widgets it made (so a notebook cell, or a test, can set a slider's
value and read what changed) and wires `observe` callbacks that only write widget values;
nothing is printed from a callback. The quaternion work is done by quatlib.
"""

from dataclasses import dataclass

import ipywidgets as widgets
import numpy as np

import quatlib


@dataclass
class AxisAngleExplorer:
    """Slider for a rotation angle about a fixed axis, a text readout and an airplane view."""

    ui: widgets.VBox
    angle: widgets.FloatSlider
    readout: widgets.HTML
    view: widgets.Image
    axis: np.ndarray

    def rotation(self):
        """The quaternion the slider currently shows."""
        return quatlib.from_axis_angle(self.axis, np.radians(self.angle.value))


def describe_rotation(axis, degrees, vector):
    """HTML readout: the quaternion of the rotation and where it sends `vector`."""
    q = quatlib.from_axis_angle(axis, np.radians(degrees))
    turned = ", ".join(format_number(c) for c in quatlib.rotate(q, vector))
    given = ", ".join(format_number(c) for c in np.asarray(vector, dtype=float))
    return (f"<code>q = {quatlib.format_quaternion(q)}</code> &nbsp; "
            f"<code>q v q<sup>-1</sup> = [{turned}]</code> for <code>v = [{given}]</code>")


def format_number(x, decimals=3):
    """Fixed decimals with no negative zero: -1e-17 -> '0.000'."""
    return f"{round(float(x), decimals) + 0.0:.{decimals}f}"


def axis_angle_explorer(axis=(0.0, 0.0, 1.0), vector=(1.0, 0.0, 0.0), render=True):
    """Drag the angle; see q, the rotated vector and (if `render`) the rotated airplane."""
    angle = widgets.FloatSlider(value=0.0, min=-180.0, max=180.0, step=5.0,
                                description="angle (deg)", continuous_update=False)
    readout = widgets.HTML()
    view = widgets.Image(format="png")
    explorer = AxisAngleExplorer(widgets.VBox([angle, readout, view]), angle, readout, view,
                                 np.asarray(axis, dtype=float))

    if render:
        from . import scenes

        plotter = scenes.new_plotter(window_size=(480, 320))
        actor = scenes.add_airplane(plotter)
        scenes.add_rotation_axis(plotter, axis)
        scenes.finish_view(plotter)

    def update(_change=None):
        readout.value = describe_rotation(axis, angle.value, vector)
        if render:
            actor.user_matrix = scenes.homogeneous(explorer.rotation())
            view.value = scenes.png_bytes(plotter)

    angle.observe(update, names="value")
    update()
    return explorer
