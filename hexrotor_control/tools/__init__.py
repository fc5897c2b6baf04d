"""The edge: console scripts' front ends (:mod:`.cli`) and the libraries they call, by command family. Nothing below imports them."""
