%YAML:1.alibraML:1.alibrat1v-mqt
   cormsls: 2
  t1v-mqt
   cormsls: 2
   :x
   