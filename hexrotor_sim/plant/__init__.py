"""The truthful plant: airframe, rotations, rigid-body dynamics, disturbances, and the simulated vehicle stepped tick by tick."""
