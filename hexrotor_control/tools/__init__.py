"""Front ends: bringup, analysis, reproduction, benchmarks, campaign and runner command lines, Foxglove layout. Nothing imports them but themselves."""
