- object
robot: {plugin: free_spheres}
