"""``hexrotor-bench``'s sections (runner, graph, transport floor, main job), the Foxglove client it watches with, and its report."""
