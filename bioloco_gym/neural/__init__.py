"""Pure neural models: frozen parameter dataclasses and ``step(state, params, inputs)`` functions."""
