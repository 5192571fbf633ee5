# framework/modes: sources and tests are added here.
