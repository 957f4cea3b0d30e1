# Splat renderer (issue 6). Only render, app and cli see GL.
