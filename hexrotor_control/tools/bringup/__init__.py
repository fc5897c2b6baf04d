"""The node graph started for one scenario: its spec, node processes, the composed one-process graph, the monitor, the report, figure workers, keep-awake."""
