"""The ROS-free closed loop: one run (:mod:`.run`), many at once (:mod:`.batch`), Monte Carlo campaigns (:mod:`.campaign`). No ROS import."""
