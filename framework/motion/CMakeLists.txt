# framework/motion: sources and tests are added here.
