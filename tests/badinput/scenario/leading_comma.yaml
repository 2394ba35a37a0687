  name: x
 , 0]]
