# An alias inside its own anchor.
workspace_lower: &g [1, *g]
