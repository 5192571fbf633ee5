# framework/world: sources and tests are added here.
