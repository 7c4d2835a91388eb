local scene = sand.scene {}
return scene
