"""The airplane flown through key orientations by several interpolation methods, side by side.

One off-screen plotter with a panel per method; each frame moves the airplanes with
``actor.user_matrix`` (cheap) and either returns the image or appends it to an MP4 movie.
Each panel also shows the whole path traced by a pointer sticking out of the nose (gray), with
the keys' positions of that pointer as black dots.
"""

import numpy as np

import quatlib

from . import scenes

METHODS = ("nlerp", "slerp", "squad")
PANEL = (320, 320)            # multiples of 16: no resizing by the video encoder
NOSE = np.array([1.6, 0.0, 0.0])     # the trail runs at this point of the body x axis


def flight_paths(keys, s, methods=METHODS):
    """{method: orientations (len(s), 4)} through `keys` at global times `s` (key i at s = i)."""
    return {method: quatlib.interpolate(keys, s, method) for method in methods}


def new_flight_scene(keys, trails, panel=PANEL):
    """A plotter with one panel per method in `trails` ({method: path}); returns (plotter, actors)."""
    plotter = scenes.new_plotter(shape=(1, len(trails)),
                                 window_size=(panel[0] * len(trails), panel[1]))
    actors = []
    for column, (method, path) in enumerate(trails.items()):
        plotter.subplot(0, column)
        nose_path = quatlib.rotate(path, NOSE)
        plotter.add_mesh(scenes.pv.lines_from_points(nose_path), color="gray", line_width=2)
        plotter.add_mesh(scenes.pv.PolyData(quatlib.rotate(keys, NOSE)), color="black",
                         point_size=10, render_points_as_spheres=True)
        airplane = scenes.add_airplane(plotter)
        pointer = plotter.add_mesh(scenes.pv.Line((1.0, 0, 0), tuple(NOSE)), color="crimson",
                                   line_width=4)
        actors.append((airplane, pointer))
        centre = 0.5 * nose_path.mean(axis=0)          # between the airplane and its trail
        eye = centre + np.array([3.4, -4.4, 4.0])
        scenes.finish_view(plotter, method, camera=[tuple(eye), tuple(centre), (0, 0, 1)])
    return plotter, actors


def show(plotter, actors, orientations):
    """Move each panel's airplane (and its nose pointer) to its orientation."""
    for pair, q in zip(actors, orientations):
        for actor in pair:
            actor.user_matrix = scenes.homogeneous(q)


def frame(keys, s_value, methods=METHODS, s_trail=None):
    """One side-by-side image (PIL) of the flight at global time `s_value`."""
    s_trail = np.linspace(0, len(keys) - 1, 200) if s_trail is None else s_trail
    plotter, actors = new_flight_scene(keys, flight_paths(keys, s_trail, methods))
    show(plotter, actors, [quatlib.interpolate(keys, s_value, m) for m in methods])
    image = scenes.snapshot(plotter)
    plotter.close()
    return image


def write_movie(keys, s, path, fps=24, methods=METHODS):
    """Write the flight at times `s` (one frame each) to an MP4 file; returns its size in bytes."""
    import os

    paths = flight_paths(keys, s, methods)
    plotter, actors = new_flight_scene(keys, paths)
    plotter.open_movie(str(path), framerate=fps, quality=6)
    for k in range(len(s)):
        show(plotter, actors, [paths[m][k] for m in methods])
        plotter.write_frame()
    plotter.close()
    return os.path.getsize(path)
