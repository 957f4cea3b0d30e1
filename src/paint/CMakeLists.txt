# Paintings: input scripts, painting documents (issues 4, 5).
