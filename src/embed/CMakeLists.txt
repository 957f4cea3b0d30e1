# Stroke embedding (issue 4).
